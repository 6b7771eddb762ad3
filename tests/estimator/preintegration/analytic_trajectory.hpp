// Test helper: a smooth analytic 3-D trajectory (circle with sinusoidal z, heading along the
// tangent, small roll/pitch oscillations) with exact IMU readings, shared by the
// preintegration and factor tests.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gf::test {

struct AnalyticTrajectory {
  double r = 2.0, w = 0.8;                 // circle radius (m) and angular speed (rad/s)
  double hz = 0.2, kz = 3.0;               // z amplitude (m) and frequency (rad/s)
  double roll_a = 0.1, roll_f = 2.0;       // rad, rad/s
  double pitch_a = 0.05, pitch_f = 1.5;    // rad, rad/s
  Eigen::Vector3d g_w{0.0, 0.0, -9.81};    // gravity acceleration, m/s^2

  Eigen::Vector3d p(double t) const { return {r * std::cos(w * t), r * std::sin(w * t), hz * std::sin(kz * t)}; }
  Eigen::Vector3d v(double t) const {
    return {-r * w * std::sin(w * t), r * w * std::cos(w * t), hz * kz * std::cos(kz * t)};
  }
  Eigen::Vector3d a(double t) const {
    return {-r * w * w * std::cos(w * t), -r * w * w * std::sin(w * t), -hz * kz * kz * std::sin(kz * t)};
  }
  // ZYX Euler angles and their rates.
  double yaw(double t) const { return w * t + M_PI / 2; }
  double pitch(double t) const { return pitch_a * std::sin(pitch_f * t); }
  double roll(double t) const { return roll_a * std::sin(roll_f * t); }
  Eigen::Quaterniond q(double t) const {
    return Eigen::Quaterniond(Eigen::AngleAxisd(yaw(t), Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(pitch(t), Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(roll(t), Eigen::Vector3d::UnitX()));
  }
  /// Body angular rate (IMU frame), rad/s.
  Eigen::Vector3d gyro(double t) const {
    const double ph = roll(t), th = pitch(t);
    const double dps = w, dth = pitch_a * pitch_f * std::cos(pitch_f * t), dph = roll_a * roll_f * std::cos(roll_f * t);
    return {dph - dps * std::sin(th), dth * std::cos(ph) + dps * std::sin(ph) * std::cos(th),
            -dth * std::sin(ph) + dps * std::cos(ph) * std::cos(th)};
  }
  /// Specific force (IMU frame), m/s^2: R^T (a - g).
  Eigen::Vector3d acc(double t) const { return q(t).conjugate() * (a(t) - g_w); }
};

}  // namespace gf::test
