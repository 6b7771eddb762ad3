// Wheel-odometer factor (autodiff) over (pose_i 7, pose_j 7) = IMU poses T_w_i, T_w_j, with the
// fixed wheel extrinsic T_i_o (wheel frame in the IMU frame) held in the functor.
// Residual 6 = sqrt_information * [R_w_oi^T (p_w_oj - p_w_oi) - dp ; 2 vec(dq^-1 q_oi_oj)],
// where T_w_o = T_w_i * T_i_o and (dp, dq) the wheel preintegration. sqrt_information is
// recomputed from the shared preintegration at each evaluation.
#pragma once

#include <memory>

#include <ceres/autodiff_cost_function.h>

#include "estimator/factors/pose_manifold.hpp"
#include "estimator/preintegration/wheel_preintegration.hpp"

namespace gf {

/// Relative pose of the wheel frame between two IMU poses: T_oi_oj = (T_w_i T_i_o)^-1 T_w_j T_i_o.
template <typename T>
void wheelRelativePose(const T* pose_i, const T* pose_j, const Eigen::Vector3d& p_i_o, const Eigen::Quaterniond& q_i_o,
                       Eigen::Matrix<T, 3, 1>* p_oi_oj, Eigen::Quaternion<T>* q_oi_oj) {
  const PoseView<T> Ti(pose_i), Tj(pose_j);
  // References: cast<double>() returns the argument itself, cast<Jet>() a temporary (kept alive).
  const Eigen::Quaternion<T>& qio = q_i_o.cast<T>();
  const Eigen::Matrix<T, 3, 1>& pio = p_i_o.cast<T>();
  const Eigen::Quaternion<T> q_w_oi = Eigen::Quaternion<T>(Ti.q) * qio;
  const Eigen::Quaternion<T> q_w_oj = Eigen::Quaternion<T>(Tj.q) * qio;
  const Eigen::Matrix<T, 3, 1> p_w_oi = Eigen::Matrix<T, 3, 1>(Ti.p) + Eigen::Quaternion<T>(Ti.q) * pio;
  const Eigen::Matrix<T, 3, 1> p_w_oj = Eigen::Matrix<T, 3, 1>(Tj.p) + Eigen::Quaternion<T>(Tj.q) * pio;
  *p_oi_oj = q_w_oi.conjugate() * (p_w_oj - p_w_oi);
  *q_oi_oj = q_w_oi.conjugate() * q_w_oj;
}

struct WheelFactor {
  WheelFactor(std::shared_ptr<const WheelPreintegration> pre, const Eigen::Vector3d& p_i_o, const Eigen::Quaterniond& q_i_o)
      : pre_(std::move(pre)), p_i_o_(p_i_o), q_i_o_(q_i_o.normalized()) {}

  template <typename T>
  bool operator()(const T* pose_i, const T* pose_j, T* residual) const {
    Eigen::Matrix<T, 3, 1> p_rel;
    Eigen::Quaternion<T> q_rel;
    wheelRelativePose(pose_i, pose_j, p_i_o_, q_i_o_, &p_rel, &q_rel);
    Eigen::Matrix<T, 6, 1> r;
    r.template head<3>() = p_rel - pre_->deltaP().cast<T>();
    const Eigen::Quaternion<T> q_err = pre_->deltaQ().cast<T>().conjugate() * q_rel;
    r.template tail<3>() = (q_err.w() < T(0) ? T(-2) : T(2)) * q_err.vec();
    Eigen::Map<Eigen::Matrix<T, 6, 1>> out(residual);
    out = pre_->sqrtInformation().cast<T>() * r;
    return true;
  }

  /// New autodiff cost function (the caller / ceres::Problem owns it).
  static ceres::CostFunction* create(std::shared_ptr<const WheelPreintegration> pre, const Eigen::Vector3d& p_i_o,
                                     const Eigen::Quaterniond& q_i_o) {
    return new ceres::AutoDiffCostFunction<WheelFactor, 6, 7, 7>(new WheelFactor(std::move(pre), p_i_o, q_i_o));
  }

 private:
  std::shared_ptr<const WheelPreintegration> pre_;
  Eigen::Vector3d p_i_o_;     // wheel-frame origin in the IMU frame, m
  Eigen::Quaterniond q_i_o_;  // R_i_o
};

}  // namespace gf
