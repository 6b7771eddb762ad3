// Reprojection factor with analytic Jacobians for a FIXED camera extrinsic, over
// (pose_i 7, pose_j 7, inv_depth 1). Same residual as gf::ReprojectionFactor (the autodiff
// reference, used when the extrinsic is estimated); ~10x cheaper, which keeps the per-frame
// solve inside the real-time budget. Jacobians are given w.r.t. the ambient pose coordinates
// in the form J_tangent * PlusJacobian^T, exact after Ceres' multiplication by PlusJacobian
// (pose manifold: p Euclidean, q EigenQuaternionManifold); checked against the autodiff
// factor in tests/estimator/backend/visual_factor_test.cpp.
#pragma once

#include <ceres/manifold.h>
#include <ceres/sized_cost_function.h>

#include "estimator/types/pose.hpp"

namespace gf {

class VisualFactorFixedExtrinsic : public ceres::SizedCostFunction<2, 7, 7, 1> {
 public:
  /// pts_i / pts_j: unit-plane observations (z = 1) in the anchor frame i and frame j;
  /// sqrt_info: 1 / (unit-plane std); T_i_c: camera in IMU, constant.
  VisualFactorFixedExtrinsic(const Eigen::Vector3d& pts_i, const Eigen::Vector3d& pts_j,
                             double sqrt_info, const Pose& T_i_c)
      : pts_i_(pts_i), pts_j_(pts_j), s_(sqrt_info), R_ic_(T_i_c.R()), p_ic_(T_i_c.p) {}

  bool Evaluate(double const* const* x, double* residuals, double** jac) const override {
    const Eigen::Map<const Eigen::Vector3d> pi(x[0]), pj(x[1]);
    const Eigen::Quaterniond qi(x[0][6], x[0][3], x[0][4], x[0][5]);
    const Eigen::Quaterniond qj(x[1][6], x[1][3], x[1][4], x[1][5]);
    const double rho = x[2][0];
    const Eigen::Matrix3d Ri = qi.toRotationMatrix(), Rj = qj.toRotationMatrix();
    const Eigen::Vector3d P_ci = pts_i_ / rho;
    const Eigen::Vector3d P_ii = R_ic_ * P_ci + p_ic_;
    const Eigen::Vector3d RP = Ri * P_ii;
    const Eigen::Vector3d P_w = RP + pi;
    const Eigen::Vector3d d = P_w - pj;
    const Eigen::Vector3d P_ij = Rj.transpose() * d;
    const Eigen::Vector3d P = R_ic_.transpose() * (P_ij - p_ic_);
    const double iz = 1.0 / P.z();
    residuals[0] = s_ * (P.x() * iz - pts_j_.x());
    residuals[1] = s_ * (P.y() * iz - pts_j_.y());
    if (!jac) return true;
    Eigen::Matrix<double, 2, 3> dr;
    dr << s_ * iz, 0, -s_ * P.x() * iz * iz, 0, s_ * iz, -s_ * P.y() * iz * iz;
    const Eigen::Matrix<double, 2, 3> A = dr * R_ic_.transpose() * Rj.transpose();  // d r / d P_w
    if (jac[0]) {
      // Left rotation perturbation R <- Exp(phi) R: d P_w / d phi = -[R P_ii]x.
      setPose(jac[0], A, -A * skew(RP), qi, x[0]);
    }
    if (jac[1]) setPose(jac[1], -A, A * skew(d), qj, x[1]);
    if (jac[2]) {
      const Eigen::Vector2d J = A * Ri * R_ic_ * (-pts_i_ / (rho * rho));
      jac[2][0] = J(0);
      jac[2][1] = J(1);
    }
    return true;
  }

 private:
  // Row-major 2x7 ambient Jacobian from dr/dp (2x3) and dr/dphi (2x3, rotation vector).
  static void setPose(double* out, const Eigen::Matrix<double, 2, 3>& Jp,
                      const Eigen::Matrix<double, 2, 3>& Jphi, const Eigen::Quaterniond&,
                      const double* x) {
    // Ceres' quaternion tangent delta rotates by 2|delta| (q <- [cos|d|, sin|d| d/|d|] * q),
    // so d phi / d delta = 2 I; PlusJacobian has orthonormal columns: (PJ^T PJ = I).
    double pj[12];
    quat_.PlusJacobian(x + 3, pj);
    const Eigen::Map<const Eigen::Matrix<double, 4, 3, Eigen::RowMajor>> PJ(pj);
    const Eigen::Matrix<double, 2, 4> Jq = 2.0 * Jphi * PJ.transpose();
    Eigen::Map<Eigen::Matrix<double, 2, 7, Eigen::RowMajor>> J(out);
    J.leftCols<3>() = Jp;
    J.rightCols<4>() = Jq;
  }

  static inline const ceres::EigenQuaternionManifold quat_{};
  Eigen::Vector3d pts_i_, pts_j_;
  double s_;
  Eigen::Matrix3d R_ic_;
  Eigen::Vector3d p_ic_;
};

}  // namespace gf
