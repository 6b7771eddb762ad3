// Stationary initialization: the robot stands still at the start. Gravity direction from the
// mean accelerometer (specific force points up), gyro bias from the mean gyro, zero velocity,
// accelerometer bias zero (unobservable apart from gravity while still).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimator/types/measurements.hpp"

namespace gf {

/// Statistics over an interval used to decide whether the robot stands still.
struct StillnessStats {
  double acc_std = 0;        // sqrt(mean |acc - mean acc|^2) (all axes), m/s^2
  double gyr_std = 0;        // sqrt(mean |gyro - mean gyro|^2), rad/s
  double gyr_mean = 0;       // |mean gyro| (bias + slow rotation), rad/s
  double wheel_speed = 0;    // mean |v| of the wheel samples, m/s (0 when none)
  int n_imu = 0;
  int n_wheel = 0;
  double duration_s = 0;     // time covered by the IMU samples, s
};

StillnessStats stillnessStats(const std::vector<ImuSample>& imu,
                              const std::vector<WheelSample>& wheel);

/// IMU vote: the spreads stay within the white-noise floor (sqrt(3) n sqrt(rate), n the noise
/// density) plus the given excess, and the mean rotation rate below gyr_max.
bool imuStill(const StillnessStats& s, double acc_n, double gyr_n, double rate_hz,
              double acc_excess, double gyr_excess, double gyr_max);

struct StationaryInit {
  Eigen::Quaterniond R_w_i = Eigen::Quaterniond::Identity();  // gravity aligned, yaw 0
  Eigen::Vector3d bg = Eigen::Vector3d::Zero();               // gyro bias, rad/s
  Eigen::Vector3d acc_mean = Eigen::Vector3d::Zero();         // mean specific force, m/s^2
};

/// Gravity-aligned attitude and gyro bias from still IMU samples (needs >= 10 samples, else
/// throws std::invalid_argument). The yaw of R_w_i is set to 0 (about world z).
StationaryInit stationaryInit(const std::vector<ImuSample>& imu);

}  // namespace gf
