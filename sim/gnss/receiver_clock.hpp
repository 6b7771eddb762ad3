// TCXO receiver clock: bias b (s) and drift d (s/s) as the two-state random walk of Brown &
// Hwang (S_f = h0/2 white frequency noise, S_g = 2 pi^2 h-2 random-walk frequency noise).
#pragma once

#include <random>

#include "sim/gnss/gnss_sim_config.hpp"

namespace gf::sim {

class ReceiverClock {
 public:
  ReceiverClock(const GnssSimConfig& cfg, std::mt19937_64& rng);
  /// Advances by dt (s, >= 0) with the exact discrete process noise.
  void step(double dt_s, std::mt19937_64& rng);
  double biasS() const { return bias_s_; }    // s
  double driftSps() const { return drift_sps_; }  // s/s

 private:
  double sf_, sg_;  // spectral densities, s^2/s and s^2/s^3
  double bias_s_ = 0, drift_sps_ = 0;
};

}  // namespace gf::sim
