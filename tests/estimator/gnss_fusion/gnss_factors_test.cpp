// GNSS fusion factors: autodiff Jacobians against central numeric differences at realistic
// ECEF geometry, and zero residuals at a consistent state.
#include <random>

#include <gtest/gtest.h>

#include "estimator/gnss/geodesy.hpp"
#include "estimator/gnss_fusion/gnss_factors.hpp"
#include "estimator/gnss_fusion/global_init.hpp"
#include "tests/estimator/factors/factor_test_utils.hpp"

namespace gf::gnss_fusion {
namespace {

using ::gf::test::PoseBlock;

EnuReference elko() {
  return enuReferenceAt(gnss::geodeticToEcef({40.8324 * M_PI / 180, -115.7631 * M_PI / 180, 1600.0}));
}

TEST(GnssFactors, PseudorangeJacobianAndZeroResidual) {
  std::mt19937_64 rng(7);
  const EnuReference ref = elko();
  PoseBlock pi(::gf::test::randomVec(&rng, 5.0), ::gf::test::randomRotation(&rng));
  PoseBlock pj(::gf::test::randomVec(&rng, 5.0), ::gf::test::randomRotation(&rng));
  double ci[1] = {120.0}, cj[1] = {121.0}, anchor[3] = {2.0, -1.0, 0.5}, yaw[1] = {0.7};
  const Eigen::Vector3d lever(0.1, 0.0, 0.3);
  const double u = 0.3;
  const Eigen::Vector3d sat = ref.ref_ecef + Eigen::Vector3d(1.2e7, -0.8e7, 1.5e7);
  // Pseudorange consistent with the state: the residual is zero.
  const Eigen::Vector3d pa = (1 - u) * (pi.p() + pi.q() * lever) + u * (pj.p() + pj.q() * lever);
  const Eigen::Vector3d rx = ref.ref_ecef + ref.R_ecef_enu * (rotZ(yaw[0], pa) + Eigen::Vector3d(anchor[0], anchor[1], anchor[2]));
  const double pr = (sat - rx).norm() + 5.0 + (1 - u) * ci[0] + u * cj[0];
  const PseudorangeFactor f(pr, sat, 5.0, 2.0, u, lever, ref);
  double r = 1;
  ASSERT_TRUE(f(pi.x, pj.x, ci, cj, anchor, yaw, &r));
  EXPECT_NEAR(r, 0.0, 1e-6);
  // Central differences lose ~1e-9 m of range precision at ECEF magnitudes: check the
  // derivatives on a small-coordinate frame (same formula, arbitrary rotation).
  EnuReference small;
  small.ref_ecef = Eigen::Vector3d(30.0, -20.0, 10.0);
  small.R_ecef_enu = ::gf::test::randomRotation(&rng).toRotationMatrix();
  ::gf::test::expectAutodiffMatchesNumeric<PseudorangeFactor, 1, kPoseSize, kPoseSize, 1, 1, 3, 1>(
      PseudorangeFactor(900.0, Eigen::Vector3d(500.0, -300.0, 600.0), 5.0, 2.0, u, lever, small),
      {pi.x, pj.x, ci, cj, anchor, yaw}, 1e-6);
}

TEST(GnssFactors, DopplerJacobianAndZeroResidual) {
  std::mt19937_64 rng(8);
  const EnuReference ref = elko();
  double sbi[9], sbj[9];
  for (int k = 0; k < 9; ++k) sbi[k] = 0.3 * k - 1.0, sbj[k] = 0.2 * k - 0.5;
  double di[1] = {0.4}, dj[1] = {0.5}, yaw[1] = {-1.1};
  const Eigen::Vector3d los = ::gf::test::randomVec(&rng, 1.0).normalized();
  const Eigen::Vector3d vs(1200.0, -2500.0, 300.0);
  const double u = 0.6;
  const Eigen::Vector3d vw = (1 - u) * Eigen::Vector3d(sbi[0], sbi[1], sbi[2]) + u * Eigen::Vector3d(sbj[0], sbj[1], sbj[2]);
  const double rr = los.dot(vs - ref.R_ecef_enu * rotZ(yaw[0], vw)) + (1 - u) * di[0] + u * dj[0] - 0.02;
  const DopplerFactor f(rr, los, vs, 0.02, 0.1, u, ref);
  double r = 1;
  ASSERT_TRUE(f(sbi, sbj, di, dj, yaw, &r));
  EXPECT_NEAR(r, 0.0, 1e-9);
  ::gf::test::expectAutodiffMatchesNumeric<DopplerFactor, 1, kSpeedBiasSize, kSpeedBiasSize, 1, 1, 1>(
      DopplerFactor(rr + 0.3, los, vs, 0.02, 0.1, u, ref), {sbi, sbj, di, dj, yaw});
}

TEST(GnssFactors, ClockAndPriorJacobians) {
  double bi[1] = {10.0}, bj[1] = {10.45}, di[1] = {0.4}, dj[1] = {0.5};
  const ClockBiasDriftFactor c(1.0, 0.5);
  double r = 1;
  ASSERT_TRUE(c(bi, bj, di, dj, &r));
  EXPECT_NEAR(r, 0.0, 1e-12);  // 10.45 - 10 = (0.4 + 0.5) / 2 * 1 s
  ::gf::test::expectAutodiffMatchesNumeric<ClockBiasDriftFactor, 1, 1, 1, 1, 1>(ClockBiasDriftFactor(0.7, 0.3), {bi, bj, di, dj});
  ::gf::test::expectAutodiffMatchesNumeric<DriftSmoothFactor, 1, 1, 1>(DriftSmoothFactor(0.2), {di, dj});
  double a[3] = {1, 2, 3}, y[1] = {3.1};
  const AnchorYawPrior p(Eigen::Vector3d(1, 2, 3), -3.1, 0.3, 0.01);
  double rp[4];
  ASSERT_TRUE(p(a, y, rp));
  EXPECT_NEAR(rp[3], (6.2 - 2 * M_PI) / 0.01, 1e-6);  // wrapped across +-pi
  ::gf::test::expectAutodiffMatchesNumeric<AnchorYawPrior, 4, 3, 1>(p, {a, y});
}

TEST(GnssFactors, FramePositionYawPriorZeroAtItsValueAndJacobian) {
  // Yaw 3.0 rad with some roll and pitch: the prior reads the heading of the body x axis.
  const Eigen::Quaterniond q = Eigen::AngleAxisd(3.0, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(-0.03, Eigen::Vector3d::UnitX());
  PoseBlock pose(Eigen::Vector3d(4.0, -2.0, 0.3), q);
  double r[4];
  ASSERT_TRUE(FramePositionYawPrior(Eigen::Vector3d(4.0, -2.0, 0.3), 3.0, 0.3, 0.01)(pose.x, r));
  for (double v : r) EXPECT_NEAR(v, 0.0, 1e-9);
  const FramePositionYawPrior p(Eigen::Vector3d(3.9, -2.2, 0.0), -3.1, 0.3, 0.01);
  ASSERT_TRUE(p(pose.x, r));
  EXPECT_NEAR(r[0], 0.1 / 0.3, 1e-9);
  EXPECT_NEAR(r[3], (6.1 - 2 * M_PI) / 0.01, 1e-6);  // wrapped across +-pi
  ::gf::test::expectAutodiffMatchesNumeric<FramePositionYawPrior, 4, kPoseSize>(p, {pose.x});
}

}  // namespace
}  // namespace gf::gnss_fusion
