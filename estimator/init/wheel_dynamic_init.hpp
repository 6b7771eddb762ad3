// Wheel-dynamic initialization (Ground-Fusion): when the robot moves but vision cannot
// initialise (too few features: darkness, occlusion, textureless walls; or aggressive motion),
// the window is initialised from the wheel odometer and the gyroscope alone:
//   1. gyro bias: mean of (gyro - R_i_o (0, 0, omega_wheel)) over the window (planar motion:
//      the wheel frame only turns about its z axis);
//   2. poses: wheel preintegration with the bias-corrected gyro, chained from the first wheel
//      frame (the world origin, yaw 0);
//   3. velocities: wheel speed along the wheel x axis plus the lever-arm term w x r;
//   4. gravity: roll / pitch from the accelerometer averaged over the window with the
//      wheel-derived acceleration (finite differences of the velocities) removed.
// World frame: z up (gravity -z), origin and yaw of the first wheel frame.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimator/preintegration/wheel_preintegration.hpp"
#include "estimator/types/measurements.hpp"
#include "estimator/types/pose.hpp"

namespace gf {

/// Measurements between window frame k-1 and k (k >= 1), both ends included (as Frame::imu_raw,
/// Frame::wheel_raw: first wheel sample = value held at frame k-1's time).
struct WheelInitInterval {
  std::vector<ImuSample> imu;
  std::vector<WheelSample> wheel;
};

struct WheelDynamicInitOptions {
  double gravity = 9.81;          // m/s^2
  double min_distance_m = 0.05;   // wheel distance over the window needed, m
  double max_gravity_err = 0.1;   // | |mean specific force| / g - 1 | allowed
};

struct WheelDynamicInitResult {
  bool ok = false;
  std::string why;                       // reason when !ok
  std::vector<Pose> T_w_i;               // per frame (intervals.size() + 1)
  std::vector<Eigen::Vector3d> v_w;      // IMU velocity per frame, m/s, world
  Eigen::Vector3d bg = Eigen::Vector3d::Zero();  // rad/s
  double distance_m = 0;                 // wheel distance over the window, m
  double tilt_deg = 0;                   // angle between the first wheel z and gravity up, deg
  double gravity_norm = 0;               // |mean specific force - wheel acceleration|, m/s^2
};

WheelDynamicInitResult wheelDynamicInit(const std::vector<WheelInitInterval>& intervals,
                                        const Pose& T_i_o, const WheelPreintegrationOptions& wopt,
                                        const WheelDynamicInitOptions& o);

}  // namespace gf
