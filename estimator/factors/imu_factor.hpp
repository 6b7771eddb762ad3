// IMU preintegration factor (autodiff) over (pose_i 7, speedbias_i 9, pose_j 7, speedbias_j 9).
// Residual 15 = sqrt_information * ImuPreintegration::residualT (order [dp, dtheta, dv, dba,
// dbg]). sqrt_information (two 15x15 Cholesky factorizations) is taken from the preintegration's
// covariance once, when the factor is made, not at every evaluation: the estimator builds its
// problems after any repropagate(), so a factor must not outlive the next repropagate() of its
// preintegration.
#pragma once

#include <memory>

#include <ceres/autodiff_cost_function.h>

#include "estimator/factors/pose_manifold.hpp"
#include "estimator/preintegration/imu_preintegration.hpp"

namespace gf {

struct ImuFactor {
  ImuFactor(std::shared_ptr<const ImuPreintegration> pre, const Eigen::Vector3d& g_w)
      : pre_(std::move(pre)), sqrt_info_(pre_->sqrtInformation()), g_w_(g_w) {}

  template <typename T>
  bool operator()(const T* pose_i, const T* sb_i, const T* pose_j, const T* sb_j, T* residual) const {
    using V3 = Eigen::Matrix<T, 3, 1>;
    const PoseView<T> Ti(pose_i), Tj(pose_j);
    const V3 Vi(sb_i[0], sb_i[1], sb_i[2]), Bai(sb_i[3], sb_i[4], sb_i[5]), Bgi(sb_i[6], sb_i[7], sb_i[8]);
    const V3 Vj(sb_j[0], sb_j[1], sb_j[2]), Baj(sb_j[3], sb_j[4], sb_j[5]), Bgj(sb_j[6], sb_j[7], sb_j[8]);
    const Eigen::Quaternion<T> Qi(Ti.q), Qj(Tj.q);
    const Eigen::Matrix<T, 15, 1> r =
        pre_->residualT<T>(V3(Ti.p), Qi, Vi, Bai, Bgi, V3(Tj.p), Qj, Vj, Baj, Bgj, g_w_);
    Eigen::Map<Eigen::Matrix<T, 15, 1>> out(residual);
    out = sqrt_info_.cast<T>() * r;
    return true;
  }

  /// New autodiff cost function (the caller / ceres::Problem owns it).
  static ceres::CostFunction* create(std::shared_ptr<const ImuPreintegration> pre, const Eigen::Vector3d& g_w) {
    return new ceres::AutoDiffCostFunction<ImuFactor, 15, 7, 9, 7, 9>(new ImuFactor(std::move(pre), g_w));
  }

 private:
  std::shared_ptr<const ImuPreintegration> pre_;
  ImuPreintegration::Mat15 sqrt_info_;
  Eigen::Vector3d g_w_;  // gravity acceleration in world, m/s^2, e.g. (0, 0, -9.81)
};

}  // namespace gf
