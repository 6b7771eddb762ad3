// Gyro-aided wheel odometry: 3-D attitude integrated from the IMU gyro (bias removed), position
// from the wheel forward speed along the wheel-frame x axis rotated by that attitude. The wheel
// yaw rate is not used.
//
// Start-up: during the first init_window_s, while the wheels report standing still, the gyro
// bias is the mean gyro reading and roll/pitch come from the mean accelerometer reading. If the
// robot moves earlier (or there are too few still IMU samples), the given bias is used and the
// wheel plane is assumed level at the start. Measurements of the window are buffered and
// replayed once the start-up decision is made.
#pragma once

#include <deque>
#include <vector>

#include "estimator/baselines/baseline.hpp"

namespace gf {

struct GyroWheelOptions {
  double init_window_s = 1.0;      // start-up window for bias and gravity, s
  bool estimate_bias = true;       // false: always use gyro_bias
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();  // given gyro bias, rad/s (IMU frame)
  double still_speed_mps = 0.01;   // wheel |v| below this counts as standing still, m/s
  double still_rate_radps = 0.02;  // wheel |omega| below this counts as standing still, rad/s
  int min_still_imu = 20;          // fewer still IMU samples: do not estimate the bias
  bool sample_is_interval_mean = true;  // wheel v is the mean over the preceding interval
};

class GyroWheelOdometry : public Baseline {
 public:
  explicit GyroWheelOdometry(const Calibration& calib, GyroWheelOptions opt = {});
  std::string name() const override { return "gyro_wheel"; }
  void feed(const Measurement& m) override;
  std::vector<StampedPose> trajectory() const override { return traj_; }

  /// Gyro bias in use (estimated or given), rad/s; valid once started.
  const Eigen::Vector3d& gyroBias() const { return bg_; }
  bool started() const { return started_; }

 private:
  struct Attitude {
    TimeNs t_ns;
    Eigen::Quaterniond q;  // R_w_i
  };
  void startUp();
  void process(const Measurement& m);
  void onImu(const ImuSample& s);
  void onWheel(const WheelSample& s);
  Eigen::Quaterniond attitudeAt(TimeNs t) const;

  GyroWheelOptions opt_;
  Pose T_i_o_, T_o_i_;
  std::vector<Measurement> pending_;  // start-up buffer
  bool started_ = false;
  bool moved_ = false;                // a non-still wheel sample was seen during start-up
  Eigen::Vector3d bg_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q0_ = Eigen::Quaterniond::Identity();  // R_w_i at the first IMU sample
  std::deque<Attitude> att_;          // attitude history since the previous wheel sample
  ImuSample last_imu_;
  bool have_imu_ = false;
  WheelSample last_wheel_;
  bool have_wheel_ = false;
  Eigen::Vector3d p_w_o_ = Eigen::Vector3d::Zero();  // wheel-frame origin in world, m
  std::vector<StampedPose> traj_;
};

}  // namespace gf
