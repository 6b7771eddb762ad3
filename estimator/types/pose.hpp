// Pose helpers. Frame naming convention, used everywhere in the project:
//   T_a_b : rigid transform taking points in frame b to frame a (= pose of b expressed in a),
//           p_a = T_a_b * p_b;  R_a_b its rotation, p_a_b its translation (origin of b in a).
//   Frames: w world (z up, gravity -z), b robot body (wheel axle centre, x forward, z up),
//           i IMU, c camera (optical: x right, y down, z forward), o wheel odometer (= b).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gf {

struct Pose {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // R_a_b, unit
  Eigen::Vector3d p = Eigen::Vector3d::Zero();           // p_a_b, m

  Pose() = default;
  Pose(const Eigen::Quaterniond& q_, const Eigen::Vector3d& p_) : q(q_.normalized()), p(p_) {}

  Eigen::Matrix3d R() const { return q.toRotationMatrix(); }
  Pose inverse() const {
    Eigen::Quaterniond qi = q.conjugate();
    return Pose(qi, -(qi * p));
  }
  Pose operator*(const Pose& o) const { return Pose(q * o.q, p + q * o.p); }
  Eigen::Vector3d operator*(const Eigen::Vector3d& x) const { return q * x + p; }
  Eigen::Isometry3d iso() const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = R();
    T.translation() = p;
    return T;
  }
};

/// Skew-symmetric matrix: skew(a) * b = a x b.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

/// SO(3) exponential map.
inline Eigen::Quaterniond expSO3(const Eigen::Vector3d& w) {
  const double th = w.norm();
  if (th < 1e-10) return Eigen::Quaterniond(1.0, 0.5 * w.x(), 0.5 * w.y(), 0.5 * w.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(th, w / th));
}

/// SO(3) logarithm.
inline Eigen::Vector3d logSO3(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.w() < 0 ? Eigen::Quaterniond(-q_in.coeffs()) : q_in;
  const double sn = q.vec().norm();
  if (sn < 1e-10) return 2.0 * q.vec();
  const double th = 2.0 * std::atan2(sn, q.w());
  return th * q.vec() / sn;
}

/// Yaw (rotation about world z) of a rotation, rad.
inline double yawOf(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

/// Interpolate between two poses (slerp + lerp), s in [0,1].
inline Pose interpolate(const Pose& a, const Pose& b, double s) {
  return Pose(a.q.slerp(s, b.q), (1.0 - s) * a.p + s * b.p);
}

}  // namespace gf
