// Raw wheel dead-reckoning: integrates the wheel speed and yaw rate of each WheelSample in the
// plane of the wheel frame o (mid-point heading), then reports the IMU frame via T_i_o.
#pragma once

#include <vector>

#include "estimator/baselines/baseline.hpp"

namespace gf {

struct WheelOdometryOptions {
  // true: a sample's v and omega are the means over the interval since the previous sample
  // (differenced encoder ticks) and drive that interval; false: instantaneous values, the
  // interval uses the average of its two end samples (trapezoid).
  bool sample_is_interval_mean = true;
};

class WheelOdometry : public Baseline {
 public:
  explicit WheelOdometry(const Calibration& calib, WheelOdometryOptions opt = {});
  std::string name() const override { return "wheel_odometry"; }
  void feed(const Measurement& m) override;
  std::vector<StampedPose> trajectory() const override { return traj_; }

 private:
  void integrate(const WheelSample& s);

  WheelOdometryOptions opt_;
  Pose T_o_i_;        // IMU in the wheel frame
  Pose T_w_O_;        // world anchor of the planar odometry frame O (O = o at the first sample)
  double x_ = 0, y_ = 0, theta_ = 0;  // wheel frame o in O: position (m), heading (rad)
  WheelSample last_;
  bool started_ = false;
  std::vector<StampedPose> traj_;
};

}  // namespace gf
