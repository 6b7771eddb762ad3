// IMU factor: residual ~ 0 at the true states; autodiff Jacobian vs central numeric diff.
#include "estimator/factors/imu_factor.hpp"

#include <gtest/gtest.h>

#include "estimator/types/pose.hpp"
#include "tests/estimator/factors/factor_test_utils.hpp"
#include "tests/estimator/preintegration/analytic_trajectory.hpp"

namespace gf {
namespace {

using test::AnalyticTrajectory;

constexpr double kT0 = 0.3, kDt = 0.005;
constexpr int kSteps = 200;

struct ImuCase {
  AnalyticTrajectory tr;
  Eigen::Vector3d ba{0.03, -0.02, 0.01}, bg{0.005, -0.003, 0.002};
  std::shared_ptr<ImuPreintegration> pre;
  test::PoseBlock pose_i{Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()}, pose_j = pose_i;
  double sb_i[9], sb_j[9];
  ImuCase() {
    pre = std::make_shared<ImuPreintegration>(tr.acc(kT0) + ba, tr.gyro(kT0) + bg, ba, bg, ImuNoise{});
    for (int k = 1; k <= kSteps; ++k) pre->push(kDt, tr.acc(kT0 + k * kDt) + ba, tr.gyro(kT0 + k * kDt) + bg);
    const double t1 = kT0 + kSteps * kDt;
    pose_i = test::PoseBlock(tr.p(kT0), tr.q(kT0));
    pose_j = test::PoseBlock(tr.p(t1), tr.q(t1));
    fill(sb_i, tr.v(kT0));
    fill(sb_j, tr.v(t1));
  }
  void fill(double* sb, const Eigen::Vector3d& v) const {
    for (int k = 0; k < 3; ++k) {
      sb[k] = v[k];
      sb[3 + k] = ba[k];
      sb[6 + k] = bg[k];
    }
  }
  std::vector<double*> params() { return {pose_i.x, sb_i, pose_j.x, sb_j}; }
};

TEST(ImuFactor, ResidualIsZeroAtTruth) {
  ImuCase c;
  std::unique_ptr<ceres::CostFunction> cost(ImuFactor::create(c.pre, c.tr.g_w));
  std::vector<double> r;
  std::vector<std::vector<double>> J;
  test::evaluate(*cost, c.params(), &r, &J);
  ASSERT_EQ(r.size(), 15u);
  double n2 = 0.0;
  for (double v : r) n2 += v * v;
  EXPECT_LT(std::sqrt(n2), 0.05);  // whitened: integration error << noise
  // A 10 cm position error at j is clearly visible.
  c.pose_j.x[0] += 0.1;
  test::evaluate(*cost, c.params(), &r, &J);
  n2 = 0.0;
  for (double v : r) n2 += v * v;
  EXPECT_GT(std::sqrt(n2), 5.0);
}

TEST(ImuFactor, AutodiffMatchesNumericAtRandomPoint) {
  ImuCase c;
  std::mt19937_64 rng(7);
  for (double* b : {c.pose_i.x, c.pose_j.x}) {
    const Eigen::Vector3d dp = test::randomVec(&rng, 0.2);
    Eigen::Quaterniond q(b[6], b[3], b[4], b[5]);
    q = q * expSO3(test::randomVec(&rng, 0.1));
    poseToBlock(Eigen::Vector3d(b[0], b[1], b[2]) + dp, q, b);
  }
  for (double* sb : {c.sb_i, c.sb_j}) {
    const Eigen::Vector3d dv = test::randomVec(&rng, 0.2), dba = test::randomVec(&rng, 0.02), dbg = test::randomVec(&rng, 0.005);
    for (int k = 0; k < 3; ++k) {
      sb[k] += dv[k];
      sb[3 + k] += dba[k];
      sb[6 + k] += dbg[k];
    }
  }
  test::expectAutodiffMatchesNumeric<ImuFactor, 15, 7, 9, 7, 9>(ImuFactor(c.pre, c.tr.g_w), c.params(), 1e-6);
  EXPECT_FALSE(::testing::Test::HasFailure()) << "autodiff and numeric Jacobians differ (see above)";
}

}  // namespace
}  // namespace gf
