// Reprojection factor (inverse depth): zero at truth, Huber-scale convention, Jacobians.
#include "estimator/factors/reprojection_factor.hpp"

#include <gtest/gtest.h>

#include "estimator/types/pose.hpp"
#include "tests/estimator/factors/factor_test_utils.hpp"

namespace gf {
namespace {

struct ReprojCase {
  Pose T_w_i, T_w_j, T_i_c;
  Eigen::Vector3d P_ci{0.6, -0.4, 3.0};  // feature in the anchor camera, m
  Eigen::Vector3d pts_i, pts_j;
  double inv_depth;
  test::PoseBlock bi{T_w_i.p, T_w_i.q}, bj = bi, bc = bi;
  explicit ReprojCase(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    T_w_i = Pose(test::randomRotation(&rng), test::randomVec(&rng, 5.0));
    T_i_c = Pose(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d(1, -1, 1).normalized())),
                 Eigen::Vector3d(0.05, 0.02, 0.1));
    T_w_j = T_w_i * Pose(expSO3(test::randomVec(&rng, 0.1)), test::randomVec(&rng, 0.3));
    const Eigen::Vector3d P_w = T_w_i * (T_i_c * P_ci);
    const Eigen::Vector3d P_cj = (T_w_j * T_i_c).inverse() * P_w;
    pts_i = P_ci / P_ci.z();
    pts_j = P_cj / P_cj.z();
    inv_depth = 1.0 / P_ci.z();
    bi = test::PoseBlock(T_w_i.p, T_w_i.q);
    bj = test::PoseBlock(T_w_j.p, T_w_j.q);
    bc = test::PoseBlock(T_i_c.p, T_i_c.q);
  }
  std::vector<double*> params() { return {bi.x, bj.x, bc.x, &inv_depth}; }
};

TEST(ReprojectionFactor, ZeroAtTruthAndScaledByFocal) {
  ReprojCase c(3);
  std::unique_ptr<ceres::CostFunction> cost(ReprojectionFactor::create(c.pts_i, c.pts_j, 600.0));
  std::vector<double> r;
  std::vector<std::vector<double>> J;
  test::evaluate(*cost, c.params(), &r, &J);
  EXPECT_LT(std::hypot(r[0], r[1]), 1e-9);
  // Move the observation in j by 3 px (at focal 600): residual = 3 / 1.5 = 2.
  const Eigen::Vector3d shifted = c.pts_j + Eigen::Vector3d(3.0 / 600.0, 0.0, 0.0);
  std::unique_ptr<ceres::CostFunction> cost2(ReprojectionFactor::create(c.pts_i, shifted, 600.0));
  test::evaluate(*cost2, c.params(), &r, &J);
  EXPECT_NEAR(r[0], -2.0, 1e-9);
  EXPECT_NEAR(r[1], 0.0, 1e-9);
}

TEST(ReprojectionFactor, AutodiffMatchesNumericAtRandomPoint) {
  ReprojCase c(4);
  std::mt19937_64 rng(5);
  c.inv_depth *= 1.2;  // away from truth
  c.bj.x[0] += 0.05;
  test::expectAutodiffMatchesNumeric<ReprojectionFactor, 2, 7, 7, 7, 1>(ReprojectionFactor(c.pts_i, c.pts_j, 460.0),
                                                                        c.params(), 1e-6);
  EXPECT_FALSE(::testing::Test::HasFailure()) << "autodiff and numeric Jacobians differ (see above)";
}

}  // namespace
}  // namespace gf
