#include "sim/gnss/receiver_clock.hpp"

#include <cmath>

namespace gf::sim {

ReceiverClock::ReceiverClock(const GnssSimConfig& cfg, std::mt19937_64& rng)
    : sf_(cfg.clock_h0 / 2.0), sg_(2.0 * M_PI * M_PI * cfg.clock_hm2) {
  std::normal_distribution<double> n(0.0, 1.0);
  bias_s_ = cfg.clock_bias_init_s * n(rng);
  drift_sps_ = cfg.clock_drift_init_sps * n(rng);
}

void ReceiverClock::step(double dt, std::mt19937_64& rng) {
  if (!(dt > 0)) return;
  // Q = [Sf dt + Sg dt^3/3, Sg dt^2/2; Sg dt^2/2, Sg dt]; sample by its Cholesky factor.
  const double q11 = sf_ * dt + sg_ * dt * dt * dt / 3.0;
  const double q12 = sg_ * dt * dt / 2.0;
  const double q22 = sg_ * dt;
  const double l11 = std::sqrt(q11);
  const double l21 = l11 > 0 ? q12 / l11 : 0.0;
  const double l22 = std::sqrt(std::max(0.0, q22 - l21 * l21));
  std::normal_distribution<double> n(0.0, 1.0);
  const double w1 = n(rng), w2 = n(rng);
  bias_s_ += drift_sps_ * dt + l11 * w1;
  drift_sps_ += l21 * w1 + l22 * w2;
}

}  // namespace gf::sim
