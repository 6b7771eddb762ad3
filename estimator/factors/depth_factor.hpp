// Depth factors from the RGB-D camera (autodiff). Chosen residual space: DEPTH (metres), because
// the sensor noise model sigma(d) = k d^2 + c is defined there:
//   DepthFactor  over (inv_depth 1):                 r = (1 / inv_depth - d_m) / sigma(d_m)
//   DepthFactorJ over (pose_i, pose_j, T_i_c, inv_depth): depth of the feature in camera j,
//                                                     r = (P_cj.z - d_mj) / sigma(d_mj)
// d_m is the planar depth along the optical axis (z in the camera frame, as RgbdFrame.depth);
// with unit-plane observations (z = 1), 1 / inv_depth is exactly that z.
#pragma once

#include <ceres/autodiff_cost_function.h>

#include "estimator/factors/reprojection_factor.hpp"

namespace gf {

/// Depth-camera noise model: sigma(d) = k d^2 + c.
struct DepthNoise {
  double k = 0.0025;  // quadratic coefficient, 1/m
  double c = 0.003;   // constant floor, m
  double sigma(double d_m) const { return k * d_m * d_m + c; }  // m
};

struct DepthFactor {
  DepthFactor(double depth_m, const DepthNoise& n) : d_m_(depth_m), inv_sigma_(1.0 / n.sigma(depth_m)) {}

  template <typename T>
  bool operator()(const T* inv_depth, T* residual) const {
    residual[0] = (T(1) / inv_depth[0] - T(d_m_)) * T(inv_sigma_);
    return true;
  }

  static ceres::CostFunction* create(double depth_m, const DepthNoise& n) {
    return new ceres::AutoDiffCostFunction<DepthFactor, 1, 1>(new DepthFactor(depth_m, n));
  }

 private:
  double d_m_;        // measured depth in the anchor camera, m
  double inv_sigma_;  // 1/m
};

struct DepthFactorJ {
  /// pts_i: unit-plane observation in the anchor frame; depth_j_m: measured depth in camera j.
  DepthFactorJ(const Eigen::Vector3d& pts_i, double depth_j_m, const DepthNoise& n)
      : pts_i_(pts_i), d_m_(depth_j_m), inv_sigma_(1.0 / n.sigma(depth_j_m)) {}

  template <typename T>
  bool operator()(const T* pose_i, const T* pose_j, const T* T_i_c, const T* inv_depth, T* residual) const {
    const Eigen::Matrix<T, 3, 1> P_ci = pts_i_.cast<T>() / inv_depth[0];
    const Eigen::Matrix<T, 3, 1> P_cj = transferAnchorToCamJ(pose_i, pose_j, T_i_c, P_ci);
    residual[0] = (P_cj.z() - T(d_m_)) * T(inv_sigma_);
    return true;
  }

  static ceres::CostFunction* create(const Eigen::Vector3d& pts_i, double depth_j_m, const DepthNoise& n) {
    return new ceres::AutoDiffCostFunction<DepthFactorJ, 1, 7, 7, 7, 1>(new DepthFactorJ(pts_i, depth_j_m, n));
  }

 private:
  Eigen::Vector3d pts_i_;
  double d_m_;        // m
  double inv_sigma_;  // 1/m
};

}  // namespace gf
