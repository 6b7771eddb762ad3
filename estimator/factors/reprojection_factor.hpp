// Visual reprojection factor with inverse-depth parameterisation (autodiff) over
// (pose_i 7, pose_j 7, T_i_c 7, inv_depth 1):
//   P_ci = pts_i / inv_depth   (anchor camera i; pts_i = (x, y, 1) on the unit plane)
//   P_cj = T_i_c^-1 T_w_j^-1 T_w_i T_i_c P_ci
//   residual (2) = sqrt_info * (P_cj.xy / P_cj.z - pts_j.xy),  sqrt_info = focal / 1.5 (1/unit-plane)
// Observations are undistorted normalised image coordinates. The back-end adds
// ceres::HuberLoss(1.0) (a residual of 1 = 1.5 px at the given focal length).
#pragma once

#include <ceres/autodiff_cost_function.h>

#include "estimator/factors/pose_manifold.hpp"

namespace gf {

/// Point in the anchor camera frame i moved to camera frame j (all poses as 7-blocks).
template <typename T>
Eigen::Matrix<T, 3, 1> transferAnchorToCamJ(const T* pose_i, const T* pose_j, const T* T_i_c,
                                            const Eigen::Matrix<T, 3, 1>& P_ci) {
  const PoseView<T> Ti(pose_i), Tj(pose_j), Tic(T_i_c);
  const Eigen::Quaternion<T> qi(Ti.q), qj(Tj.q), qic(Tic.q);
  const Eigen::Matrix<T, 3, 1> P_ii = qic * P_ci + Eigen::Matrix<T, 3, 1>(Tic.p);
  const Eigen::Matrix<T, 3, 1> P_w = qi * P_ii + Eigen::Matrix<T, 3, 1>(Ti.p);
  const Eigen::Matrix<T, 3, 1> P_ij = qj.conjugate() * (P_w - Eigen::Matrix<T, 3, 1>(Tj.p));
  return qic.conjugate() * (P_ij - Eigen::Matrix<T, 3, 1>(Tic.p));
}

struct ReprojectionFactor {
  /// pts_i, pts_j: unit-plane observations (z = 1) in anchor frame i and frame j;
  /// focal_px: focal length used to scale the residual (sqrt_info = focal_px / 1.5).
  ReprojectionFactor(const Eigen::Vector3d& pts_i, const Eigen::Vector3d& pts_j, double focal_px)
      : pts_i_(pts_i), pts_j_(pts_j), sqrt_info_(focal_px / 1.5) {}

  template <typename T>
  bool operator()(const T* pose_i, const T* pose_j, const T* T_i_c, const T* inv_depth, T* residual) const {
    const Eigen::Matrix<T, 3, 1> P_ci = pts_i_.cast<T>() / inv_depth[0];
    const Eigen::Matrix<T, 3, 1> P_cj = transferAnchorToCamJ(pose_i, pose_j, T_i_c, P_ci);
    residual[0] = T(sqrt_info_) * (P_cj.x() / P_cj.z() - T(pts_j_.x()));
    residual[1] = T(sqrt_info_) * (P_cj.y() / P_cj.z() - T(pts_j_.y()));
    return true;
  }

  static ceres::CostFunction* create(const Eigen::Vector3d& pts_i, const Eigen::Vector3d& pts_j, double focal_px) {
    return new ceres::AutoDiffCostFunction<ReprojectionFactor, 2, 7, 7, 7, 1>(
        new ReprojectionFactor(pts_i, pts_j, focal_px));
  }

 private:
  Eigen::Vector3d pts_i_, pts_j_;  // unit-plane points (x, y, 1)
  double sqrt_info_;               // 1 / unit-plane std
};

}  // namespace gf
