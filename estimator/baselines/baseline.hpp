// Baseline estimators (the paper's comparison systems), run by the scenario harness on the same
// measurement stream as the full estimator.
//
// Output convention for every baseline: poses T_w_i of the IMU frame i in a world frame w with
// z up (gravity along -z), anchored so that the first output pose has zero position and zero
// yaw (ZYX yaw, gf::yawOf); roll and pitch are kept. Extrinsics: wheel frame o, IMU frame i,
// T_i_o from gf::Calibration. Measurements must be fed in stream order
// (gf::dataset::measurementBefore); types a baseline does not use are ignored.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "estimator/io/tum.hpp"
#include "estimator/types/calibration.hpp"
#include "estimator/types/measurements.hpp"
#include "estimator/types/pose.hpp"

namespace gf {

class Baseline {
 public:
  virtual ~Baseline() = default;
  /// The factory name, e.g. "wheel_odometry".
  virtual std::string name() const = 0;
  virtual void feed(const Measurement& m) = 0;
  /// Poses so far: t in seconds (toSec(t_ns)) strictly increasing, T = T_w_i. Ready for writeTum.
  virtual std::vector<StampedPose> trajectory() const = 0;
};

/// Names accepted by makeBaseline: "wheel_odometry", "gyro_wheel", "eskf".
std::vector<std::string> baselineNames();

/// Creates a baseline with default options. Throws gf::InputError for an unknown name (the
/// message lists the valid ones).
std::unique_ptr<Baseline> makeBaseline(const std::string& name, const Calibration& calib);

namespace baseline_detail {

/// Rotation about z by yaw (rad).
inline Eigen::Quaterniond yawRotation(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

/// T_w_x such that T_w_x * T_x_i0 has zero position and zero yaw (a z-rotation plus a shift).
inline Pose levelAnchor(const Pose& T_x_i0) {
  const Eigen::Quaterniond r = yawRotation(-yawOf(T_x_i0.q));
  return Pose(r, -(r * T_x_i0.p));
}

/// R_w_i with zero yaw whose gravity direction matches the specific force f_i (m/s^2, IMU frame)
/// of an unaccelerated IMU: f_i = R_w_i^T * (0, 0, g).
inline Eigen::Quaterniond attitudeFromGravity(const Eigen::Vector3d& f_i) {
  const double roll = std::atan2(f_i.y(), f_i.z());
  const double pitch = std::atan2(-f_i.x(), std::hypot(f_i.y(), f_i.z()));
  return Eigen::Quaterniond(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

/// Appends (t, T) keeping times strictly increasing: a pose at the last time replaces it.
inline void appendPose(std::vector<StampedPose>& traj, TimeNs t_ns, const Pose& T) {
  const double t = toSec(t_ns);
  if (!traj.empty() && traj.back().t >= t) {
    traj.back().T = T;
    return;
  }
  traj.push_back({t, T});
}

}  // namespace baseline_detail
}  // namespace gf
