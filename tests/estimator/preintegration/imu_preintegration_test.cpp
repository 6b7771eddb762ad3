// IMU preintegration: analytic trajectory, bias Jacobians vs re-integration, covariance vs
// Monte-Carlo, residual and repropagation.
#include "estimator/preintegration/imu_preintegration.hpp"

#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "estimator/types/pose.hpp"
#include "tests/estimator/preintegration/analytic_trajectory.hpp"

namespace gf {
namespace {

using test::AnalyticTrajectory;

constexpr double kT0 = 0.3, kDt = 0.005;  // start time (s), 200 Hz
constexpr int kSteps = 200;               // 1 s

ImuPreintegration integrate(const AnalyticTrajectory& tr, const Eigen::Vector3d& ba, const Eigen::Vector3d& bg,
                            const Eigen::Vector3d& lin_ba, const Eigen::Vector3d& lin_bg, int steps = kSteps) {
  ImuPreintegration pre(tr.acc(kT0) + ba, tr.gyro(kT0) + bg, lin_ba, lin_bg, ImuNoise{});
  for (int k = 1; k <= steps; ++k) {
    const double t = kT0 + k * kDt;
    pre.push(kDt, tr.acc(t) + ba, tr.gyro(t) + bg);
  }
  return pre;
}

TEST(AnalyticTrajectory, GyroMatchesFiniteDifferenceOfRotation) {
  const AnalyticTrajectory tr;
  const double t = 0.7, h = 1e-6;
  const Eigen::Vector3d w_fd = logSO3(tr.q(t - h).conjugate() * tr.q(t + h)) / (2 * h);
  EXPECT_LT((w_fd - tr.gyro(t)).norm(), 1e-6);
}

TEST(ImuPreintegration, NoiseFreeMatchesAnalyticRelativeMotion) {
  const AnalyticTrajectory tr;
  const Eigen::Vector3d ba(0.05, -0.03, 0.02), bg(0.01, -0.02, 0.005);
  const ImuPreintegration pre = integrate(tr, ba, bg, ba, bg);
  const double t1 = kT0 + kSteps * kDt, T = t1 - kT0;
  ASSERT_NEAR(pre.sumDt(), T, 1e-12);
  const Eigen::Quaterniond qi = tr.q(kT0);
  const Eigen::Vector3d dp_true = qi.conjugate() * (tr.p(t1) - tr.p(kT0) - tr.v(kT0) * T - 0.5 * tr.g_w * T * T);
  const Eigen::Vector3d dv_true = qi.conjugate() * (tr.v(t1) - tr.v(kT0) - tr.g_w * T);
  const Eigen::Quaterniond dq_true = qi.conjugate() * tr.q(t1);
  std::printf("noise-free 1 s @ 200 Hz: |dp err| %.3g m, |dv err| %.3g m/s, rot err %.3g rad\n",
              (pre.deltaP() - dp_true).norm(), (pre.deltaV() - dv_true).norm(),
              logSO3(dq_true.conjugate() * pre.deltaQ()).norm());
  EXPECT_LT((pre.deltaP() - dp_true).norm(), 1e-3);  // brief: < 1 mm over 1 s
  EXPECT_LT((pre.deltaP() - dp_true).norm(), 1e-4);  // measured: well below
  EXPECT_LT((pre.deltaV() - dv_true).norm(), 1e-3);
  EXPECT_LT(logSO3(dq_true.conjugate() * pre.deltaQ()).norm(), 1e-5);
  // The residual at the true states is ~0 (and invariant to the quaternion sign).
  const Eigen::Matrix<double, 15, 1> r = pre.residual(tr.p(kT0), qi, tr.v(kT0), ba, bg, tr.p(t1),
                                                      Eigen::Quaterniond(-tr.q(t1).coeffs()), tr.v(t1), ba, bg, tr.g_w);
  EXPECT_LT(r.norm(), 1e-3);
}

// Central differences of the deltas w.r.t. each bias component (re-integrating) against the
// propagated Jacobian blocks. The propagation is the exact derivative of the discrete scheme.
TEST(ImuPreintegration, BiasJacobiansMatchNumericReintegration) {
  const AnalyticTrajectory tr;
  const Eigen::Vector3d ba(0.05, -0.03, 0.02), bg(0.01, -0.02, 0.005);
  const ImuPreintegration pre = integrate(tr, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), ba, bg);
  const Eigen::Matrix<double, 15, 15>& J = pre.jacobian();
  const double h = 1e-5;
  for (int which = 0; which < 2; ++which) {
    for (int c = 0; c < 3; ++c) {
      Eigen::Vector3d e = Eigen::Vector3d::Unit(c) * h;
      const bool acc = which == 0;
      const ImuPreintegration plus = integrate(tr, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                               acc ? Eigen::Vector3d(ba + e) : ba, acc ? bg : Eigen::Vector3d(bg + e));
      const ImuPreintegration minus = integrate(tr, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                                acc ? Eigen::Vector3d(ba - e) : ba, acc ? bg : Eigen::Vector3d(bg - e));
      const int col = (acc ? ImuIdx::BA : ImuIdx::BG) + c;
      const Eigen::Vector3d num_p = (plus.deltaP() - minus.deltaP()) / (2 * h);
      const Eigen::Vector3d num_v = (plus.deltaV() - minus.deltaV()) / (2 * h);
      const Eigen::Vector3d num_q = logSO3(minus.deltaQ().conjugate() * plus.deltaQ()) / (2 * h);
      EXPECT_LT((num_p - J.block<3, 1>(ImuIdx::P, col)).norm(), 1e-6) << "col " << col;
      EXPECT_LT((num_v - J.block<3, 1>(ImuIdx::V, col)).norm(), 1e-6) << "col " << col;
      EXPECT_LT((num_q - J.block<3, 1>(ImuIdx::R, col)).norm(), 1e-6) << "col " << col;
    }
  }
  // Sanity: the blocks are not trivially zero (dp/dba ~ -T^2/2 R).
  EXPECT_GT((J.block<3, 3>(ImuIdx::P, ImuIdx::BA).norm()), 0.3);
  EXPECT_GT((J.block<3, 3>(ImuIdx::R, ImuIdx::BG).norm()), 0.5);
}

TEST(ImuPreintegration, FirstOrderBiasCorrectionApproximatesRepropagation) {
  const AnalyticTrajectory tr;
  const Eigen::Vector3d ba_true(0.04, -0.02, 0.03), bg_true(0.01, 0.015, -0.01);
  // Integrated with zero linearisation bias; the residual at the true state (with the true
  // biases) must be small thanks to the bias correction, and large without it.
  const ImuPreintegration pre = integrate(tr, ba_true, bg_true, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const double t1 = kT0 + kSteps * kDt;
  const auto res = [&](const Eigen::Vector3d& ba, const Eigen::Vector3d& bg) {
    return pre.residual(tr.p(kT0), tr.q(kT0), tr.v(kT0), ba, bg, tr.p(t1), tr.q(t1), tr.v(t1), ba, bg, tr.g_w);
  };
  const double corrected = res(ba_true, bg_true).head<9>().norm();
  const double uncorrected = res(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()).head<9>().norm();
  // Remaining error is second order (gravity rotated by the gyro-bias angle^2 ~ 1e-3 m).
  EXPECT_LT(corrected, 2e-3);
  EXPECT_GT(uncorrected, 20 * corrected);
  // Halving the bias error shrinks the corrected residual ~4x (second order).
  const ImuPreintegration half = integrate(tr, 0.5 * ba_true, 0.5 * bg_true, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const double corrected_half = half.residual(tr.p(kT0), tr.q(kT0), tr.v(kT0), 0.5 * ba_true, 0.5 * bg_true, tr.p(t1),
                                              tr.q(t1), tr.v(t1), 0.5 * ba_true, 0.5 * bg_true, tr.g_w).head<9>().norm();
  EXPECT_NEAR(corrected / corrected_half, 4.0, 0.8);
  std::printf("bias correction: corrected %.3g, uncorrected %.3g, half-bias corrected %.3g\n", corrected, uncorrected,
              corrected_half);
}

TEST(ImuPreintegration, RepropagateEqualsFreshIntegration) {
  const AnalyticTrajectory tr;
  const Eigen::Vector3d ba(0.02, 0.01, -0.03), bg(-0.004, 0.003, 0.002);
  ImuPreintegration pre = integrate(tr, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                    Eigen::Vector3d::Zero());
  pre.repropagate(ba, bg);
  const ImuPreintegration fresh = integrate(tr, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), ba, bg);
  EXPECT_LT((pre.deltaP() - fresh.deltaP()).norm(), 1e-12);
  EXPECT_LT((pre.deltaV() - fresh.deltaV()).norm(), 1e-12);
  EXPECT_LT((pre.covariance() - fresh.covariance()).norm(), 1e-15);
  EXPECT_EQ(pre.linearizedBa(), ba);
  EXPECT_EQ(pre.samples().size(), static_cast<size_t>(kSteps));
  EXPECT_THROW(pre.push(0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), std::invalid_argument);
}

// Error of one noisy integration: [dp, dtheta, dv, ba(T)-ba0, bg(T)-bg0] w.r.t. the noise-free one.
Eigen::Matrix<double, 15, 1> noisyRunError(const AnalyticTrajectory& tr, const ImuPreintegration& nominal,
                                           const ImuNoise& n, std::mt19937_64* rng) {
  std::normal_distribution<double> N(0.0, 1.0);
  const auto randn = [&]() { return Eigen::Vector3d(N(*rng), N(*rng), N(*rng)); };
  const double sa = n.acc_n / std::sqrt(kDt), sg = n.gyr_n / std::sqrt(kDt);
  Eigen::Vector3d ba = Eigen::Vector3d::Zero(), bg = Eigen::Vector3d::Zero();
  ImuPreintegration pre(tr.acc(kT0) + sa * randn(), tr.gyro(kT0) + sg * randn(), ba, bg, n);
  for (int k = 1; k <= kSteps; ++k) {
    ba += n.acc_w * std::sqrt(kDt) * randn();
    bg += n.gyr_w * std::sqrt(kDt) * randn();
    const double t = kT0 + k * kDt;
    pre.push(kDt, tr.acc(t) + ba + sa * randn(), tr.gyro(t) + bg + sg * randn());
  }
  Eigen::Matrix<double, 15, 1> e;
  e << pre.deltaP() - nominal.deltaP(), logSO3(nominal.deltaQ().conjugate() * pre.deltaQ()),
      pre.deltaV() - nominal.deltaV(), ba, bg;
  return e;
}

TEST(ImuPreintegration, CovarianceMatchesMonteCarlo) {
  const AnalyticTrajectory tr;
  ImuNoise n;  // inflate the random walks so that their effect is visible
  n.acc_w = 2e-2;
  n.gyr_w = 2e-3;
  ImuPreintegration nominal(tr.acc(kT0), tr.gyro(kT0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), n);
  for (int k = 1; k <= kSteps; ++k) nominal.push(kDt, tr.acc(kT0 + k * kDt), tr.gyro(kT0 + k * kDt));
  std::mt19937_64 rng(42);
  const int runs = 3000;
  Eigen::Matrix<double, 15, 15> S = Eigen::Matrix<double, 15, 15>::Zero();
  for (int i = 0; i < runs; ++i) {
    const Eigen::Matrix<double, 15, 1> e = noisyRunError(tr, nominal, n, &rng);
    S += e * e.transpose();
  }
  S /= runs;
  const Eigen::Matrix<double, 15, 15>& P = nominal.covariance();
  const Eigen::Matrix<double, 15, 1> ratio = S.diagonal().cwiseQuotient(P.diagonal());
  std::printf("Monte-Carlo/propagated variance ratio: min %.3f max %.3f\n", ratio.minCoeff(), ratio.maxCoeff());
  for (int b = 0; b < 5; ++b) {
    const Eigen::Matrix3d Pb = P.block<3, 3>(3 * b, 3 * b), Sb = S.block<3, 3>(3 * b, 3 * b);
    for (int d = 0; d < 3; ++d) {
      EXPECT_NEAR(Sb(d, d) / Pb(d, d), 1.0, 0.10) << "block " << b << " diag " << d;
    }
    EXPECT_LT((Sb - Pb).norm() / Pb.norm(), 0.10) << "block " << b;
  }
}

}  // namespace
}  // namespace gf
