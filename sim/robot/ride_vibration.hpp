// Ride vibration felt by the IMU mount: the rigid-body MuJoCo model on a flat floor gives an
// exactly smooth accelerometer (std < 1e-9 m/s^2 driving), while a real robot's chassis
// vibrates with wheel speed (tyre tread, floor texture, gearbox). Modelled as band-limited
// (default 5-60 Hz), zero-mean Gaussian acceleration / angular rate whose std grows linearly
// with the mean wheel ground speed; zero at rest. Zero DC gain: integrating it does not drift
// (the ground-truth trajectory stays the rigid-body one).
#pragma once

#include <cstdint>
#include <random>

#include <Eigen/Core>

#include "sim/sensors/imu_model.hpp"

namespace gf::sim {

struct RideVibrationOptions {
  bool enabled = true;
  double band_low_hz = 5.0;    // high-pass corner, Hz
  double band_high_hz = 60.0;  // low-pass corner, Hz
  // std per unit of mean wheel ground speed ((|w_l| + |w_r|) / 2 * r), per IMU axis
  Eigen::Vector3d acc_per_mps{0.1, 0.1, 0.2};     // (m/s^2) / (m/s)
  Eigen::Vector3d gyr_per_mps{0.01, 0.01, 0.004};  // (rad/s) / (m/s)
};

class RideVibration {
 public:
  RideVibration(const RideVibrationOptions& opt, double physics_dt_s, std::uint64_t seed);

  /// Advances one physics step at the given mean wheel ground speed (m/s, >= 0); the
  /// outputs are in the IMU frame.
  void step(double wheel_speed_mps, Eigen::Vector3d& acc, Eigen::Vector3d& gyr);

 private:
  Eigen::Vector3d bandNoise(Butterworth2& hi, Butterworth2& lo);
  double unitScale(double dt_s) const;

  RideVibrationOptions opt_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Butterworth2 acc_hi_, acc_lo_, gyr_hi_, gyr_lo_;
  double scale_ = 1.0;  // makes the band-passed unit white noise unit-variance
};

}  // namespace gf::sim
