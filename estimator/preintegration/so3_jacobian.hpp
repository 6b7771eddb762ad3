// SO(3) right Jacobian, shared by the IMU and wheel preintegrations.
#pragma once

#include <cmath>

#include "estimator/types/pose.hpp"

namespace gf {

/// Right Jacobian of SO(3) at phi: Exp(phi + d) ~ Exp(phi) Exp(Jr(phi) d).
inline Eigen::Matrix3d rightJacobianSO3(const Eigen::Vector3d& phi) {
  const double th = phi.norm();
  const Eigen::Matrix3d K = skew(phi);
  if (th < 1e-8) return Eigen::Matrix3d::Identity() - 0.5 * K;
  const double th2 = th * th;
  return Eigen::Matrix3d::Identity() - (1.0 - std::cos(th)) / th2 * K +
         (th - std::sin(th)) / (th2 * th) * K * K;
}

}  // namespace gf
