// Mid-point IMU preintegration: deltas, error-state Jacobian and covariance propagation.
#include "estimator/preintegration/imu_preintegration.hpp"

#include <cmath>
#include <stdexcept>

#include "estimator/preintegration/so3_jacobian.hpp"

namespace gf {
namespace {
using Mat3 = Eigen::Matrix3d;
}  // namespace

ImuPreintegration::ImuPreintegration(const Eigen::Vector3d& acc0, const Eigen::Vector3d& gyr0,
                                     const Eigen::Vector3d& ba, const Eigen::Vector3d& bg, const ImuNoise& n)
    : noise_(n), acc0_(acc0), gyr0_(gyr0), lin_ba_(ba), lin_bg_(bg) {
  reset();
}

void ImuPreintegration::reset() {
  acc_prev_ = acc0_;
  gyr_prev_ = gyr0_;
  delta_p_.setZero();
  delta_v_.setZero();
  delta_q_.setIdentity();
  sum_dt_ = 0.0;
  jacobian_.setIdentity();
  covariance_.setZero();
}

void ImuPreintegration::push(double dt, const Eigen::Vector3d& acc, const Eigen::Vector3d& gyr) {
  if (!(dt > 0.0)) throw std::invalid_argument("ImuPreintegration::push: dt must be > 0");
  steps_.push_back({dt, acc, gyr});
  integrateStep(dt, acc, gyr);
}

void ImuPreintegration::repropagate(const Eigen::Vector3d& ba, const Eigen::Vector3d& bg) {
  lin_ba_ = ba;
  lin_bg_ = bg;
  reset();
  for (const ImuStep& s : steps_) integrateStep(s.dt, s.acc, s.gyr);
}

// One mid-point step k -> k+1. Error state [dp, dtheta, dv, dba, dbg] (dtheta right-perturbed),
// noise [n_a (averaged acc), n_g (averaged gyro), n_ba, n_bg]; F is the exact Jacobian of the
// discrete step, so jacobian_ is the exact derivative of the deltas w.r.t. the biases.
void ImuPreintegration::integrateStep(double dt, const Eigen::Vector3d& acc1, const Eigen::Vector3d& gyr1) {
  const Eigen::Vector3d w = 0.5 * (gyr_prev_ + gyr1) - lin_bg_;
  const Eigen::Vector3d phi = w * dt;
  const Eigen::Quaterniond dq = expSO3(phi);
  const Mat3 R0 = delta_q_.toRotationMatrix();
  const Eigen::Quaterniond q1 = (delta_q_ * dq).normalized();
  const Mat3 R1 = q1.toRotationMatrix();
  const Eigen::Vector3d a0 = acc_prev_ - lin_ba_, a1 = acc1 - lin_ba_;
  const Eigen::Vector3d a = 0.5 * (R0 * a0 + R1 * a1);

  const Mat3 dRt = dq.toRotationMatrix().transpose();
  const Mat3 Jr = rightJacobianSO3(phi);
  const Mat3 A_th = -0.5 * (R0 * skew(a0) + R1 * skew(a1) * dRt);  // d a / d dtheta0
  const Mat3 A_b = -0.5 * (R0 + R1);                                // d a / d dba (and n_a)
  const Mat3 A_g = 0.5 * R1 * skew(a1) * Jr * dt;                   // d a / d dbg
  const double h = 0.5 * dt * dt;

  Mat15 F = Mat15::Identity();
  F.block<3, 3>(ImuIdx::P, ImuIdx::R) = h * A_th;
  F.block<3, 3>(ImuIdx::P, ImuIdx::V) = dt * Mat3::Identity();
  F.block<3, 3>(ImuIdx::P, ImuIdx::BA) = h * A_b;
  F.block<3, 3>(ImuIdx::P, ImuIdx::BG) = h * A_g;
  F.block<3, 3>(ImuIdx::R, ImuIdx::R) = dRt;
  F.block<3, 3>(ImuIdx::R, ImuIdx::BG) = -Jr * dt;
  F.block<3, 3>(ImuIdx::V, ImuIdx::R) = dt * A_th;
  F.block<3, 3>(ImuIdx::V, ImuIdx::BA) = dt * A_b;
  F.block<3, 3>(ImuIdx::V, ImuIdx::BG) = dt * A_g;

  Eigen::Matrix<double, 15, 12> G = Eigen::Matrix<double, 15, 12>::Zero();
  G.block<3, 3>(ImuIdx::P, 0) = h * A_b;
  G.block<3, 3>(ImuIdx::P, 3) = -h * A_g;
  G.block<3, 3>(ImuIdx::R, 3) = Jr * dt;
  G.block<3, 3>(ImuIdx::V, 0) = dt * A_b;
  G.block<3, 3>(ImuIdx::V, 3) = -dt * A_g;
  G.block<3, 3>(ImuIdx::BA, 6).setIdentity();
  G.block<3, 3>(ImuIdx::BG, 9).setIdentity();
  Eigen::Matrix<double, 12, 1> q;
  q << Eigen::Vector3d::Constant(noise_.acc_n * noise_.acc_n / dt),
      Eigen::Vector3d::Constant(noise_.gyr_n * noise_.gyr_n / dt),
      Eigen::Vector3d::Constant(noise_.acc_w * noise_.acc_w * dt),
      Eigen::Vector3d::Constant(noise_.gyr_w * noise_.gyr_w * dt);

  jacobian_ = F * jacobian_;
  covariance_ = F * covariance_ * F.transpose() + G * q.asDiagonal() * G.transpose();
  delta_p_ += delta_v_ * dt + h * a;
  delta_v_ += a * dt;
  delta_q_ = q1;
  sum_dt_ += dt;
  acc_prev_ = acc1;
  gyr_prev_ = gyr1;
}

ImuPreintegration::Mat15 ImuPreintegration::sqrtInformation() const {
  const Mat15 cov = 0.5 * (covariance_ + covariance_.transpose()) + 1e-12 * Mat15::Identity();
  const Mat15 info = cov.llt().solve(Mat15::Identity());
  return Eigen::LLT<Mat15>(0.5 * (info + info.transpose())).matrixU();
}

}  // namespace gf
