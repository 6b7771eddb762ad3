// Wheel-anomaly detection (Ground-Fusion): the translation between the previous and the current
// image predicted by the IMU (from the current velocity / bias estimates) is compared with the
// wheel-preintegrated one; a difference above epsilon flags the interval (slip, suspension,
// carpet pulled under the robot) and the estimator drops that interval's wheel factor.
// Both translations are of the IMU frame, expressed in the IMU frame at the previous image.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimator/preintegration/imu_preintegration.hpp"
#include "estimator/preintegration/wheel_preintegration.hpp"
#include "estimator/types/pose.hpp"

namespace gf {

struct WheelAnomalyOptions {
  double threshold_m = 0.015;   // epsilon at the reference interval, m (paper: 0.015-0.02)
  double ref_interval_s = 1.0 / 15;  // interval epsilon refers to (15 Hz images), s; longer
                                     // intervals scale epsilon linearly (never below it)
};

struct WheelAnomalyCheck {
  double diff_m = 0;                // |dp_wheel - dp_imu|, m
  double threshold_m = 0;           // effective epsilon for this interval, m
  bool anomaly = false;
  Eigen::Vector3d dp_imu = Eigen::Vector3d::Zero();    // m, IMU frame at i
  Eigen::Vector3d dp_wheel = Eigen::Vector3d::Zero();  // m, IMU frame at i
};

/// q_w_i, v_w: attitude and velocity (m/s, world) of the IMU at the previous image; g_w the
/// gravity acceleration (world, m/s^2); T_i_o the wheel frame in the IMU frame.
WheelAnomalyCheck checkWheelAnomaly(const Eigen::Quaterniond& q_w_i, const Eigen::Vector3d& v_w,
                                    const Eigen::Vector3d& g_w, const ImuPreintegration& imu,
                                    const WheelPreintegration& wheel, const Pose& T_i_o,
                                    const WheelAnomalyOptions& o);

}  // namespace gf
