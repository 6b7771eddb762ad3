// State of the estimator's sensor-outage fallbacks (estimator_fallback.cpp) and of the
// inconsistency failure checks (estimator_steps.cpp): camera / IMU loss, dead-reckoned poses.
#pragma once

#include <map>

#include "estimator/backend/dead_reckoning.hpp"
#include "estimator/monitors/tilt_monitor.hpp"
#include "estimator/types/measurements.hpp"
#include "estimator/types/pose.hpp"

namespace gf {

struct FallbackState {
  FallbackState(const Pose& T_i_o, const Eigen::Vector3d& up_i, const TiltOptions& t)
      : dr(T_i_o), tilt(up_i, t) {}
  DeadReckoning dr;
  TiltMonitor tilt;                   // robot knocked over (tipped_over / upright)
  std::map<TimeNs, Pose> propagated;  // T_w_b published by dead reckoning, by wheel time
  TimeNs last_frame_fed_ns = -1;      // newest image fed (processed or pending)
  double frame_period_s = 0;          // nominal camera period, running estimate, s
  bool camera_lost = false;           // no image for > camera_lost_periods periods
  bool imu_lost = false;              // IMU sample gap > imu_gap_max_s
  Eigen::Vector3d dr_bg = Eigen::Vector3d::Zero();  // gyro bias for dead reckoning, rad/s
  double wheel_excess_s = 0;          // how long |v_est| has exceeded |v_wheel| + margin, s
};

}  // namespace gf
