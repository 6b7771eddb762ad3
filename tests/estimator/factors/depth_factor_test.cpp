// Depth factors: noise model, zero at truth, Jacobians.
#include "estimator/factors/depth_factor.hpp"

#include <gtest/gtest.h>

#include "estimator/types/pose.hpp"
#include "tests/estimator/factors/factor_test_utils.hpp"

namespace gf {
namespace {

TEST(DepthFactor, NoiseModelAndResidual) {
  const DepthNoise n;
  EXPECT_NEAR(n.sigma(2.0), 0.0025 * 4.0 + 0.003, 1e-15);
  double rho = 1.0 / 2.5;
  std::unique_ptr<ceres::CostFunction> cost(DepthFactor::create(2.5, n));
  std::vector<double> r;
  std::vector<std::vector<double>> J;
  test::evaluate(*cost, {&rho}, &r, &J);
  EXPECT_NEAR(r[0], 0.0, 1e-12);
  rho = 1.0 / 2.6;  // 10 cm too far
  test::evaluate(*cost, {&rho}, &r, &J);
  EXPECT_NEAR(r[0], 0.1 / n.sigma(2.5), 1e-9);
  EXPECT_NEAR(J[0][0], -1.0 / (rho * rho) / n.sigma(2.5), 1e-6);
  test::expectAutodiffMatchesNumeric<DepthFactor, 1, 1>(DepthFactor(2.5, n), {&rho});
}

TEST(DepthFactorJ, ZeroAtTruthAndJacobians) {
  std::mt19937_64 rng(9);
  const Pose T_w_i(test::randomRotation(&rng), test::randomVec(&rng, 4.0));
  const Pose T_i_c(Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX())), Eigen::Vector3d(0.1, 0, 0));
  const Pose T_w_j = T_w_i * Pose(expSO3(test::randomVec(&rng, 0.1)), test::randomVec(&rng, 0.3));
  const Eigen::Vector3d P_ci(-0.3, 0.2, 2.0);
  const Eigen::Vector3d P_cj = (T_w_j * T_i_c).inverse() * (T_w_i * (T_i_c * P_ci));
  test::PoseBlock bi(T_w_i.p, T_w_i.q), bj(T_w_j.p, T_w_j.q), bc(T_i_c.p, T_i_c.q);
  double rho = 1.0 / P_ci.z();
  const Eigen::Vector3d pts_i = P_ci / P_ci.z();
  std::unique_ptr<ceres::CostFunction> cost(DepthFactorJ::create(pts_i, P_cj.z(), DepthNoise{}));
  std::vector<double> r;
  std::vector<std::vector<double>> J;
  test::evaluate(*cost, {bi.x, bj.x, bc.x, &rho}, &r, &J);
  EXPECT_NEAR(r[0], 0.0, 1e-9);
  rho *= 0.9;
  test::expectAutodiffMatchesNumeric<DepthFactorJ, 1, 7, 7, 7, 1>(DepthFactorJ(pts_i, P_cj.z(), DepthNoise{}),
                                                                  {bi.x, bj.x, bc.x, &rho});
}

}  // namespace
}  // namespace gf
