// PoseManifold invariants (the checks of Ceres' EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD, written
// out because the test programs link gtest without gmock).
#include "estimator/factors/pose_manifold.hpp"

#include <gtest/gtest.h>

#include "tests/estimator/factors/factor_test_utils.hpp"

namespace gf {
namespace {

using Vec = Eigen::VectorXd;
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Vec plus(const ceres::Manifold& m, const Vec& x, const Vec& d) {
  Vec y(m.AmbientSize());
  EXPECT_TRUE(m.Plus(x.data(), d.data(), y.data()));
  return y;
}
Vec minus(const ceres::Manifold& m, const Vec& y, const Vec& x) {
  Vec d(m.TangentSize());
  EXPECT_TRUE(m.Minus(y.data(), x.data(), d.data()));
  return d;
}
/// Distance between two poses that treats q and -q as equal.
double poseDist(const Vec& a, const Vec& b) {
  const double dq = std::min((a.tail<4>() - b.tail<4>()).norm(), (a.tail<4>() + b.tail<4>()).norm());
  return (a.head<3>() - b.head<3>()).norm() + dq;
}

void checkInvariants(const ceres::Manifold& m, const Vec& x, const Vec& delta, const Vec& y) {
  const double tol = 1e-9, h = 1e-6;
  const int na = m.AmbientSize(), nt = m.TangentSize();
  ASSERT_EQ(na, 7);
  ASSERT_EQ(nt, 6);
  EXPECT_LT(poseDist(plus(m, x, Vec::Zero(nt)), x), tol);                    // x [+] 0 = x
  EXPECT_LT(minus(m, x, x).norm(), tol);                                       // x [-] x = 0
  EXPECT_LT((minus(m, plus(m, x, delta), x) - delta).norm(), tol);             // (x [+] d) [-] x = d
  EXPECT_LT(poseDist(plus(m, x, minus(m, y, x)), y), tol);                     // x [+] (y [-] x) = y
  RowMat P(na, nt), M(nt, na), Pn(na, nt), Mn(nt, na);
  ASSERT_TRUE(m.PlusJacobian(x.data(), P.data()));
  ASSERT_TRUE(m.MinusJacobian(x.data(), M.data()));
  for (int i = 0; i < nt; ++i) {  // numeric PlusJacobian
    const Vec e = Vec::Unit(nt, i) * h;
    Pn.col(i) = (plus(m, x, e) - plus(m, x, -e)) / (2 * h);
  }
  for (int i = 0; i < na; ++i) {  // numeric MinusJacobian: d (y [-] x) / dy at y = x
    const Vec e = Vec::Unit(na, i) * h;
    Mn.col(i) = (minus(m, x + e, x) - minus(m, x - e, x)) / (2 * h);
  }
  EXPECT_LT((P - Pn).norm(), 1e-8);
  EXPECT_LT((M - Mn).norm(), 1e-8);
  EXPECT_LT((M * P - RowMat::Identity(nt, nt)).norm(), tol);  // MinusJacobian * PlusJacobian = I
  // RightMultiplyByPlusJacobian agrees with the explicit product.
  RowMat A = RowMat::Random(4, na), AP(4, nt);
  ASSERT_TRUE(m.RightMultiplyByPlusJacobian(x.data(), 4, A.data(), AP.data()));
  EXPECT_LT((AP - A * P).norm(), tol);
}

TEST(PoseManifold, InvariantsHoldAtRandomPoints) {
  std::unique_ptr<ceres::Manifold> m(newPoseManifold());
  std::mt19937_64 rng(21);
  for (int trial = 0; trial < 20; ++trial) {
    Vec x(7), y(7);
    poseToBlock(test::randomVec(&rng, 10.0), test::randomRotation(&rng), x.data());
    poseToBlock(test::randomVec(&rng, 10.0), test::randomRotation(&rng), y.data());
    Vec delta(6);
    delta << test::randomVec(&rng, 1.0), test::randomVec(&rng, 0.7);  // rotation part: |d| < pi/2
    checkInvariants(*m, x, delta, y);
    ASSERT_FALSE(::testing::Test::HasFailure()) << "manifold invariant broken at trial " << trial;
  }
}

TEST(PoseManifold, TangentIsTranslationThenLeftRotation) {
  PoseManifold m;
  Vec x(7);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()));
  poseToBlock(Eigen::Vector3d(1, 2, 3), q, x.data());
  Vec d(6);
  d << 0.1, 0.2, 0.3, 0.0, 0.0, 0.05;
  const Vec y = plus(m, x, d);
  EXPECT_LT((y.head<3>() - Eigen::Vector3d(1.1, 2.2, 3.3)).norm(), 1e-15);
  // Ceres' quaternion plus: Exp(d) * q with Exp(d) = [cos|d|, sin|d| d/|d|] (angle 2|d|).
  const Eigen::Quaterniond expected = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ())) * q;
  EXPECT_LT(Eigen::Quaterniond(y[6], y[3], y[4], y[5]).angularDistance(expected), 1e-12);
}

}  // namespace
}  // namespace gf

// Ceres' own invariant checks need gmock (not linked by the test CMake today); enable with
// -DGF_TEST_HAVE_GMOCK and GTest::gmock linked.
#ifdef GF_TEST_HAVE_GMOCK
#include <ceres/manifold_test_utils.h>
namespace ceres {
TEST(PoseManifold, CeresManifoldInvariants) {
  gf::PoseManifold m;
  Eigen::VectorXd x(7), y(7), d(6);
  x << 1, 2, 3, 0.1, -0.2, 0.3, 0.927;
  x.tail<4>().normalize();
  y << -1, 0.5, 2, 0.5, 0.5, -0.5, 0.5;
  d << 0.1, -0.2, 0.3, 0.2, 0.1, -0.3;
  EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD(m, x, d, y, 1e-9);
}
}  // namespace ceres
#endif
