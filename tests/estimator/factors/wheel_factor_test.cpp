// Wheel and planar factors: residual ~ 0 at the true planar motion; autodiff vs numeric diff.
#include "estimator/factors/wheel_factor.hpp"

#include <gtest/gtest.h>

#include "estimator/factors/planar_factor.hpp"
#include "estimator/types/pose.hpp"
#include "tests/estimator/factors/factor_test_utils.hpp"

namespace gf {
namespace {

// Robot drives a circle (v = 1 m/s, omega = 0.5 rad/s) for 2 s on a tilted-free floor; the
// IMU sits at a non-trivial pose in the wheel frame.
struct WheelCase {
  Pose T_i_o{Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized())), Eigen::Vector3d(0.1, -0.05, 0.2)};
  std::shared_ptr<WheelPreintegration> pre;
  test::PoseBlock pose_i{Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()}, pose_j = pose_i;
  WheelCase() {
    WheelSample s;
    s.v_mps = 1.0;
    s.omega_radps = 0.5;
    pre = std::make_shared<WheelPreintegration>(s, WheelPreintegrationOptions{});
    for (int k = 1; k <= 50; ++k) {
      s.t_ns = k * 40'000'000;
      pre->push(s);
    }
    const Pose T_w_oi(Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ())), Eigen::Vector3d(1, 2, 0.3));
    const Pose T_oi_oj(Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ())),
                       Eigen::Vector3d(2.0 * std::sin(1.0), 2.0 * (1.0 - std::cos(1.0)), 0.0));
    const Pose T_w_i = T_w_oi * T_i_o.inverse(), T_w_j = T_w_oi * T_oi_oj * T_i_o.inverse();
    pose_i = test::PoseBlock(T_w_i.p, T_w_i.q);
    pose_j = test::PoseBlock(T_w_j.p, T_w_j.q);
  }
};

double norm(const std::vector<double>& r) {
  double n2 = 0.0;
  for (double v : r) n2 += v * v;
  return std::sqrt(n2);
}

TEST(WheelFactor, ResidualIsZeroAtTruth) {
  WheelCase c;
  Eigen::Vector3d p_rel;
  Eigen::Quaterniond q_rel;
  wheelRelativePose(c.pose_i.x, c.pose_j.x, c.T_i_o.p, c.T_i_o.q, &p_rel, &q_rel);
  EXPECT_LT((p_rel - c.pre->deltaP()).norm(), 2e-4);  // mid-point vs exact arc
  EXPECT_LT(q_rel.angularDistance(c.pre->deltaQ()), 1e-9);
  std::unique_ptr<ceres::CostFunction> cost(WheelFactor::create(c.pre, c.T_i_o.p, c.T_i_o.q));
  std::vector<double> r;
  std::vector<std::vector<double>> J;
  test::evaluate(*cost, {c.pose_i.x, c.pose_j.x}, &r, &J);
  EXPECT_LT(norm(r), 0.1);
  c.pose_j.x[2] += 0.05;  // 5 cm vertical error
  test::evaluate(*cost, {c.pose_i.x, c.pose_j.x}, &r, &J);
  EXPECT_GT(norm(r), 1.0);
}

TEST(WheelFactor, AutodiffMatchesNumericAtRandomPoint) {
  WheelCase c;
  std::mt19937_64 rng(11);
  const test::PoseBlock a(test::randomVec(&rng, 3.0), test::randomRotation(&rng));
  const test::PoseBlock b(test::randomVec(&rng, 3.0), test::randomRotation(&rng));
  std::vector<double*> params{const_cast<double*>(a.x), const_cast<double*>(b.x)};
  test::expectAutodiffMatchesNumeric<WheelFactor, 6, 7, 7>(WheelFactor(c.pre, c.T_i_o.p, c.T_i_o.q), params, 1e-6);
  EXPECT_FALSE(::testing::Test::HasFailure()) << "autodiff and numeric Jacobians differ (see above)";
}

TEST(PlanarFactor, ZeroOnPlanarMotionAndScaledByNoise) {
  WheelCase c;
  PlanarNoise n;
  std::unique_ptr<ceres::CostFunction> cost(PlanarFactor::create(c.T_i_o.p, c.T_i_o.q, n));
  std::vector<double> r;
  std::vector<std::vector<double>> J;
  test::evaluate(*cost, {c.pose_i.x, c.pose_j.x}, &r, &J);
  EXPECT_LT(norm(r), 1e-9);
  // Roll the wheel frame at j by 0.02 rad about its own x and lift it by 3 cm.
  const Pose T_w_j(c.pose_j.q(), c.pose_j.p());
  const Pose T_w_oj = T_w_j * c.T_i_o;
  const Pose tilt(Eigen::Quaterniond(Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX())), Eigen::Vector3d::Zero());
  const Pose T_w_oi = Pose(c.pose_i.q(), c.pose_i.p()) * c.T_i_o;
  Pose T_w_oj2 = T_w_oj * tilt;
  T_w_oj2.p += T_w_oi.q * Eigen::Vector3d(0, 0, 0.03);
  const Pose T_w_j2 = T_w_oj2 * c.T_i_o.inverse();
  test::PoseBlock pj2(T_w_j2.p, T_w_j2.q);
  test::evaluate(*cost, {c.pose_i.x, pj2.x}, &r, &J);
  // Relative rotation = Rz(1) Rx(0.02): the tilt is sin(0.02) whatever the yaw change.
  EXPECT_NEAR(std::hypot(r[0] * n.roll_n, r[1] * n.pitch_n), std::sin(0.02), 1e-12);
  EXPECT_NEAR(r[2] * n.zpw_n, 0.03, 1e-9);
}

TEST(PlanarFactor, AutodiffMatchesNumericAtRandomPoint) {
  WheelCase c;
  std::mt19937_64 rng(12);
  const test::PoseBlock a(test::randomVec(&rng, 3.0), test::randomRotation(&rng));
  const test::PoseBlock b(test::randomVec(&rng, 3.0), test::randomRotation(&rng));
  std::vector<double*> params{const_cast<double*>(a.x), const_cast<double*>(b.x)};
  test::expectAutodiffMatchesNumeric<PlanarFactor, 3, 7, 7>(PlanarFactor(c.T_i_o.p, c.T_i_o.q, PlanarNoise{}), params);
  EXPECT_FALSE(::testing::Test::HasFailure()) << "autodiff and numeric Jacobians differ (see above)";
}

}  // namespace
}  // namespace gf
