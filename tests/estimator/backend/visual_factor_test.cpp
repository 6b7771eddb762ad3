#include "estimator/backend/visual_factor.hpp"

#include <random>

#include <gtest/gtest.h>

#include "estimator/factors/pose_manifold.hpp"
#include "estimator/factors/reprojection_factor.hpp"

namespace gf {
namespace {

// Tangent Jacobian (2 x tangent) = ambient Jacobian * PlusJacobian.
Eigen::MatrixXd tangent(const double* J_amb, int ambient, const double* x) {
  Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(J_amb, 2, ambient);
  if (ambient != 7) return J;
  PoseManifold m;
  Eigen::Matrix<double, 7, 6, Eigen::RowMajor> P;
  m.PlusJacobian(x, P.data());
  return J * P;
}

TEST(VisualFactorFixedExtrinsic, MatchesAutodiffReference) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const Pose T_i_c(expSO3(Eigen::Vector3d(1.2, -1.0, 0.3) + 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng))),
                     Eigen::Vector3d(0.1, 0.02, 0.2));
    const Pose Ti(expSO3(0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng))), Eigen::Vector3d(u(rng), u(rng), 0.1 * u(rng)));
    const Pose Tj(Ti.q * expSO3(0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng))),
                  Ti.p + 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng)));
    double pi[7], pj[7], ext[7], rho[1] = {1.0 / (2.0 + u(rng))};
    poseToBlock(Ti.p, Ti.q, pi);
    poseToBlock(Tj.p, Tj.q, pj);
    poseToBlock(T_i_c.p, T_i_c.q, ext);
    // Observations: project a point seen by both, plus noise for a non-zero residual.
    const Eigen::Vector3d a(0.1 * u(rng), 0.1 * u(rng), 1.0);
    const Eigen::Vector3d P_w = Ti * (T_i_c * (a / rho[0]));
    const Eigen::Vector3d P_cj = (Tj * T_i_c).inverse() * P_w;
    const Eigen::Vector3d b = P_cj / P_cj.z() + Eigen::Vector3d(0.01 * u(rng), 0.01 * u(rng), 0);
    VisualFactorFixedExtrinsic fast(a, b, 600.0 / 1.5, T_i_c);
    std::unique_ptr<ceres::CostFunction> ref(ReprojectionFactor::create(a, b, 600.0));
    double rf[2], rr[2];
    double jf0[14], jf1[14], jf2[2], jr0[14], jr1[14], jr2[14], jr3[2];
    const double* xf[3] = {pi, pj, rho};
    const double* xr[4] = {pi, pj, ext, rho};
    double* Jf[3] = {jf0, jf1, jf2};
    double* Jr[4] = {jr0, jr1, jr2, jr3};
    ASSERT_TRUE(fast.Evaluate(xf, rf, Jf));
    ASSERT_TRUE(ref->Evaluate(xr, rr, Jr));
    EXPECT_NEAR(rf[0], rr[0], 1e-9);
    EXPECT_NEAR(rf[1], rr[1], 1e-9);
    EXPECT_LT((tangent(jf0, 7, pi) - tangent(jr0, 7, pi)).norm(), 1e-6 * (1 + tangent(jr0, 7, pi).norm()));
    EXPECT_LT((tangent(jf1, 7, pj) - tangent(jr1, 7, pj)).norm(), 1e-6 * (1 + tangent(jr1, 7, pj).norm()));
    EXPECT_NEAR(jf2[0], jr3[0], 1e-6 * (1 + std::abs(jr3[0])));
    EXPECT_NEAR(jf2[1], jr3[1], 1e-6 * (1 + std::abs(jr3[1])));
  }
}

}  // namespace
}  // namespace gf
