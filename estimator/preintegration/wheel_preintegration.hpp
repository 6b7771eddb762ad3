// Wheel-odometer preintegration between two keyframes (mid-point rule): relative pose of the
// wheel frame o at keyframe j expressed in o at keyframe i, with its 6x6 covariance.
//
// Model: the wheel frame moves with body velocity u = (v, 0, 0) (v along wheel x, m/s) and
// angular rate w_o (rad/s). Plain mode: w_o = (0, 0, omega) from the wheel sample. IMU-gyro
// mode (use_imu_gyro): w_o = R_i_o^T (gyro_i - bg), the bias-removed IMU gyro rotated into the
// wheel frame, interpolated at the wheel time (see imuGyroInWheel) - full 3-D rotation.
// Error state / covariance order: [dp (0..2, m), dtheta (3..5, rad, right perturbation)].
// Noise: per-step stds on the mid-point rates (wheel noise is given per sample in the
// calibration); in IMU-gyro mode the rotation noise is the gyro density: variance gyr_n^2/dt.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimator/types/measurements.hpp"

namespace gf {

struct WheelPreintegrationOptions {
  bool use_imu_gyro = false;  // replace the wheel yaw rate by the IMU gyro (3-D rotation)
  double v_n = 0.02;          // forward-speed noise std, m/s
  double v_lat_n = 0.02;      // lateral / vertical speed noise std (non-holonomic slack), m/s
  double w_n = 0.05;          // yaw-rate noise std (plain mode), rad/s
  double w_rp_n = 0.05;       // roll/pitch-rate noise std (plain mode: assumed 0 +- this), rad/s
  double gyr_n = 3.0033e-3;   // gyro white noise density (IMU-gyro mode), rad/s/sqrt(Hz)
};

class WheelPreintegration {
 public:
  using Mat6 = Eigen::Matrix<double, 6, 6>;

  /// Plain mode: s0 is the wheel sample at the first keyframe. Throws if opt.use_imu_gyro.
  WheelPreintegration(const WheelSample& s0, const WheelPreintegrationOptions& opt);
  /// IMU-gyro mode (or plain mode with an explicit rate): w0_o = angular rate of the wheel
  /// frame at s0's time, rad/s, wheel frame.
  WheelPreintegration(const WheelSample& s0, const Eigen::Vector3d& w0_o, const WheelPreintegrationOptions& opt);

  /// Plain mode: integrate up to s (uses s.v_mps and s.omega_radps). Throws in IMU-gyro mode.
  void push(const WheelSample& s);
  /// Integrate up to s with the supplied wheel-frame angular rate w_o at s's time, rad/s.
  void push(const WheelSample& s, const Eigen::Vector3d& w_o);
  /// Low-level: integrate dt (s, > 0) seconds to a new speed v (m/s) and rate w_o (rad/s).
  void pushRates(double dt, double v, const Eigen::Vector3d& w_o);

  const Eigen::Vector3d& deltaP() const { return delta_p_; }     // p_oi_oj, m
  const Eigen::Quaterniond& deltaQ() const { return delta_q_; }  // q_oi_oj
  double sumDt() const { return sum_dt_; }                        // s
  const Mat6& covariance() const { return covariance_; }         // [dp, dtheta]
  const WheelPreintegrationOptions& options() const { return opt_; }
  TimeNs lastTimeNs() const { return t_last_ns_; }

  /// Upper-triangular S with S^T S = (covariance + floor I)^-1, floor = 1e-8 (m^2 / rad^2).
  Mat6 sqrtInformation() const;

 private:
  WheelPreintegrationOptions opt_;
  TimeNs t_last_ns_ = 0;
  double v_prev_ = 0.0;            // m/s
  Eigen::Vector3d w_prev_;         // rad/s, wheel frame
  Eigen::Vector3d delta_p_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond delta_q_ = Eigen::Quaterniond::Identity();
  double sum_dt_ = 0.0;
  Mat6 covariance_ = Mat6::Zero();
};

/// IMU gyro (rad/s, IMU frame) at t_ns, linearly interpolated between the two nearest IMU
/// samples around t_ns (clamped to the first / last sample outside the range). imu must be
/// sorted by time and non-empty (else throws std::invalid_argument).
Eigen::Vector3d interpolateGyro(const std::vector<ImuSample>& imu, TimeNs t_ns);

/// Angular rate of the wheel frame (rad/s, wheel frame): R_i_o^T (interpolateGyro - bg).
Eigen::Vector3d imuGyroInWheel(const std::vector<ImuSample>& imu, TimeNs t_ns, const Eigen::Vector3d& bg,
                               const Eigen::Quaterniond& q_i_o);

}  // namespace gf
