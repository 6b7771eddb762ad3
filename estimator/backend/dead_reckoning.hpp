// Wheel (+ gyro) dead reckoning from the last optimized state: the estimator's pose source
// while the camera is out (no frame for > camera_lost_periods frame periods), while the IMU is
// out, and between a reset and the re-initialization (estimator_fallback.cpp).
//
// Model: planar wheel odometry. The wheel frame o moves at (v, 0, 0) (wheel speed, m/s) and
// turns at the yaw rate w_o,z: the bias-removed IMU gyro rotated into o when the IMU is live,
// else the wheel's own yaw rate. Roll and pitch stay those of the start state (ground robot).
//   T_w_i(t) = T_w_i(t0) * T_i_o * T_o0_o(t) * T_i_o^-1
#pragma once

#include <deque>

#include <Eigen/Core>

#include "estimator/preintegration/wheel_preintegration.hpp"
#include "estimator/types/measurements.hpp"
#include "estimator/types/pose.hpp"

namespace gf {

class DeadReckoning {
 public:
  /// T_i_o: wheel frame in the IMU frame.
  explicit DeadReckoning(const Pose& T_i_o) : T_i_o_(T_i_o) {}

  /// Start at time t0 (ns) from the IMU pose T_w_i (world), holding the wheel sample `held`
  /// (its time is replaced by t0).
  void start(TimeNs t0, const Pose& T_w_i, WheelSample held);
  /// Integrate to wheel sample s (s.t_ns > t_ns(), else ignored). yaw_rate: wheel-frame yaw
  /// rate at s, rad/s (gyro-based or s.omega_radps).
  void push(const WheelSample& s, double yaw_rate);
  void stop() { active_ = false; }
  bool active() const { return active_; }
  TimeNs t_ns() const { return t_ns_; }
  /// Current IMU pose in the world.
  Pose T_w_i() const;

 private:
  Pose T_i_o_;
  Pose T_w_i0_;
  TimeNs t_ns_ = 0;
  bool active_ = false;
  double v_prev_ = 0, w_prev_ = 0;                              // m/s, rad/s
  Eigen::Vector3d p_o_ = Eigen::Vector3d::Zero();              // o(t) in o(t0), m
  double yaw_ = 0;                                             // o(t) in o(t0), rad
};

/// Gyro z of the wheel frame (rad/s) at t_ns from the IMU samples (bias bg removed, rotated by
/// q_i_o): interpolated between the two samples around t_ns. Returns false when no sample lies
/// within max_age_ns before t_ns (the IMU is out).
bool wheelYawRateFromImu(const std::deque<ImuSample>& imu, TimeNs t_ns, TimeNs max_age_ns,
                         const Eigen::Vector3d& bg, const Eigen::Quaterniond& q_i_o, double* yaw_rate);

}  // namespace gf
