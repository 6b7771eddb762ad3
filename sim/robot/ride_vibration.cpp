#include "sim/robot/ride_vibration.hpp"

#include <cmath>

#include "sim/world/rng_streams.hpp"

namespace gf::sim {

RideVibration::RideVibration(const RideVibrationOptions& opt, double dt_s, std::uint64_t seed)
    : opt_(opt),
      rng_(streamSeed(seed, RngStream::kRideVibration)),
      acc_hi_(opt.band_high_hz, 1.0 / dt_s),
      acc_lo_(opt.band_low_hz, 1.0 / dt_s),
      gyr_hi_(opt.band_high_hz, 1.0 / dt_s),
      gyr_lo_(opt.band_low_hz, 1.0 / dt_s) {
  scale_ = unitScale(dt_s);
}

// Std of the band-passed unit white noise, measured once on a private fixed-seed stream.
double RideVibration::unitScale(double dt_s) const {
  Butterworth2 hi(opt_.band_high_hz, 1.0 / dt_s), lo(opt_.band_low_hz, 1.0 / dt_s);
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> n(0.0, 1.0);
  double s2 = 0;
  const int warm = 2000, count = 40000;
  for (int k = 0; k < warm + count; ++k) {
    const Eigen::Vector3d y = hi.filter(Eigen::Vector3d(n(rng), n(rng), n(rng)));
    const Eigen::Vector3d b = y - lo.filter(y);
    if (k >= warm) s2 += b.squaredNorm() / 3.0;
  }
  const double sd = std::sqrt(s2 / count);
  return sd > 0 ? 1.0 / sd : 1.0;
}

Eigen::Vector3d RideVibration::bandNoise(Butterworth2& hi, Butterworth2& lo) {
  Eigen::Vector3d w;
  for (int i = 0; i < 3; ++i) w[i] = normal_(rng_);
  const Eigen::Vector3d y = hi.filter(w);
  return scale_ * (y - lo.filter(y));
}

void RideVibration::step(double speed, Eigen::Vector3d& acc, Eigen::Vector3d& gyr) {
  acc.setZero();
  gyr.setZero();
  if (!opt_.enabled) return;
  // The filters run at rest too (unit noise scaled by zero), so the stream never restarts.
  const Eigen::Vector3d a = bandNoise(acc_hi_, acc_lo_);
  const Eigen::Vector3d g = bandNoise(gyr_hi_, gyr_lo_);
  const double s = std::abs(speed);
  acc = s * opt_.acc_per_mps.cwiseProduct(a);
  gyr = s * opt_.gyr_per_mps.cwiseProduct(g);
}

}  // namespace gf::sim
