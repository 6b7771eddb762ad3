// Planar-motion soft constraint for a ground robot (autodiff) over (pose_i 7, pose_j 7) = IMU
// poses, with the fixed wheel/body extrinsic T_i_o. Between consecutive keyframes the wheel
// frame should not roll, pitch or move along its own z:
//   z_j = R_oi_oj * e_z  (the wheel z axis at j, seen from the wheel frame at i)
//   residual (3) = [ -z_j.y / roll_n, z_j.x / pitch_n, p_oi_oj.z / zpw_n ]
// For a small tilt theta, z_j ~ (theta_y, -theta_x, 1): the first two are the roll and pitch
// change (rad), independent of the yaw change between the keyframes. T_oi_oj as in
// wheelRelativePose().
#pragma once

#include <ceres/autodiff_cost_function.h>

#include "estimator/factors/wheel_factor.hpp"

namespace gf {

struct PlanarNoise {
  double roll_n = 0.01;   // rad
  double pitch_n = 0.01;  // rad
  double zpw_n = 0.01;    // m
};

struct PlanarFactor {
  PlanarFactor(const Eigen::Vector3d& p_i_o, const Eigen::Quaterniond& q_i_o, const PlanarNoise& n)
      : p_i_o_(p_i_o), q_i_o_(q_i_o.normalized()), n_(n) {}

  template <typename T>
  bool operator()(const T* pose_i, const T* pose_j, T* residual) const {
    Eigen::Matrix<T, 3, 1> p_rel;
    Eigen::Quaternion<T> q_rel;
    wheelRelativePose(pose_i, pose_j, p_i_o_, q_i_o_, &p_rel, &q_rel);
    const Eigen::Matrix<T, 3, 1> z_j = q_rel * Eigen::Matrix<T, 3, 1>(T(0), T(0), T(1));
    residual[0] = -z_j.y() / T(n_.roll_n);
    residual[1] = z_j.x() / T(n_.pitch_n);
    residual[2] = p_rel.z() / T(n_.zpw_n);
    return true;
  }

  static ceres::CostFunction* create(const Eigen::Vector3d& p_i_o, const Eigen::Quaterniond& q_i_o,
                                     const PlanarNoise& n) {
    return new ceres::AutoDiffCostFunction<PlanarFactor, 3, 7, 7>(new PlanarFactor(p_i_o, q_i_o, n));
  }

 private:
  Eigen::Vector3d p_i_o_;     // m
  Eigen::Quaterniond q_i_o_;  // R_i_o
  PlanarNoise n_;
};

}  // namespace gf
