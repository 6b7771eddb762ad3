// Wheel-anomaly detection (Ground-Fusion): the translation between the previous and the current
// image predicted by the IMU (from the current velocity / bias estimates) is compared with the
// wheel-preintegrated one; a difference above epsilon flags the interval (slip, suspension,
// carpet pulled under the robot) and the estimator drops that interval's wheel factor.
// Both translations are of the IMU frame, expressed in the IMU frame at the previous image.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimator/preintegration/imu_preintegration.hpp"
#include "estimator/preintegration/wheel_preintegration.hpp"
#include "estimator/types/measurements.hpp"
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

// Horizon check. A steady drag (carpet pull at constant speed) is invisible to one interval
// when the velocity estimate is already wrong (held at 0 by ZUPT): the IMU then predicts ~0 as
// well. Propagating the IMU alone from an older frame whose velocity was right (e.g. parked
// before the pull) integrates the pull's acceleration: the mismatch over the horizon grows as
// the drag goes on. Flagged when
//   last_diff > threshold_m                                   (the paper's per-frame rule), or
//   horizon_diff > threshold_m + excess_mps (T - ref_interval_s)  and
//   last_diff > min_last_m (dt / ref_interval_s)
// where last_diff is the newest interval's mismatch with the IMU velocity propagated over the
// horizon (so a mismatch that ended earlier in the horizon no longer flags new frames).
struct WheelAnomalyHorizonOptions {
  double threshold_m = 0.015;         // epsilon for one reference interval, m
  double ref_interval_s = 1.0 / 15;   // s
  double excess_mps = 0.015;          // allowed mean velocity mismatch over the horizon, m/s
  double min_last_m = 0.005;          // newest-interval mismatch needed, m per ref interval
};

/// One interval of the horizon: IMU preintegration and wheel relative pose T_o(k-1)_o(k).
struct AnomalyInterval {
  const ImuPreintegration* imu = nullptr;
  Pose wheel_delta;
};

struct WheelAnomalyHorizonCheck {
  WheelAnomalyCheck last;     // newest interval (IMU velocity propagated over the horizon)
  double horizon_diff_m = 0;  // |dp_wheel - dp_imu| over the whole horizon, m
  double horizon_threshold_m = 0;
  double horizon_s = 0;       // s
  bool anomaly = false;
};

/// q_w_i, v_w: IMU attitude and velocity at the horizon start; intervals oldest first (>= 1).
WheelAnomalyHorizonCheck checkWheelAnomalyHorizon(const Eigen::Quaterniond& q_w_i,
                                                  const Eigen::Vector3d& v_w, const Eigen::Vector3d& g_w,
                                                  const std::vector<AnomalyInterval>& intervals,
                                                  const Pose& T_i_o, const WheelAnomalyHorizonOptions& o);

/// First frame of the monitors' horizon, for frame times t (oldest first, at least 2): the
/// newest frame at least horizon_s before the newest one, never more than 4 horizon_s back
/// (the window may hold a long merged interval while parked), never the newest itself, and,
/// with still_since >= 0 (the robot is stationary since then), never a frame before still_since:
/// frames before the stop carry the velocity the estimate had while braking, and the parallax of
/// the last metres driven.
std::size_t horizonStart(const std::vector<TimeNs>& t, double horizon_s, TimeNs still_since = -1);

}  // namespace gf
