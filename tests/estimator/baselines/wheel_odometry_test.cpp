// WheelOdometry on noise-free synthetic data: exact on lines and circles, and the drift a
// wheel-scale error must produce.
#include <gtest/gtest.h>

#include "estimator/baselines/wheel_odometry.hpp"
#include "tests/estimator/baselines/synthetic_motion.hpp"

using namespace gf;

namespace {

test::TrajError runWheel(const test::Motion& m, const test::StreamOptions& o, const test::Motion& truth) {
  const Calibration c = test::testCalibration();
  WheelOdometry wo(c);
  const auto traj = test::run(wo, test::makeStream(m, c, o));
  EXPECT_EQ(traj.size(), 251u);  // 25 Hz over 10 s, both ends
  return test::compare(traj, truth, c);
}

}  // namespace

TEST(WheelOdometry, StraightLineIsExact) {
  const test::Motion m{0.0, 1.0, 0.0};
  const auto e = runWheel(m, {}, m);
  EXPECT_LT(e.max_pos_m, 0.01);
  EXPECT_LT(e.max_pos_m, 1e-9);
  EXPECT_LT(e.max_rot_rad, 1e-9);
}

TEST(WheelOdometry, CircleMatchesAnalyticTruth) {
  const test::Motion m{0.0, 1.0, 0.5};  // radius 2 m, 10 s = 0.8 turns
  const auto e = runWheel(m, {}, m);
  EXPECT_LT(e.max_pos_m, 0.01);
  EXPECT_LT(e.max_rot_rad, 1e-9);
}

TEST(WheelOdometry, FirstPoseIsAtOriginWithZeroYaw) {
  const Calibration c = test::testCalibration();
  WheelOdometry wo(c);
  wo.feed(ImuSample{0});  // ignored
  wo.feed(WheelSample{0, 1.0, 0.2, 0, 0});
  ASSERT_EQ(wo.trajectory().size(), 1u);
  EXPECT_LT(wo.trajectory()[0].T.p.norm(), 1e-12);
  EXPECT_NEAR(yawOf(wo.trajectory()[0].T.q), 0.0, 1e-12);
  EXPECT_EQ(wo.name(), "wheel_odometry");
}

TEST(WheelOdometry, ScaleErrorGivesProportionalDrift) {
  const test::Motion m{0.0, 1.0, 0.0};
  test::StreamOptions o;
  o.wheel_scale = 1.02;  // wheel radius 2 % too large
  const auto vs_truth = runWheel(m, o, m);
  EXPECT_NEAR(vs_truth.final_pos_m, 0.02 * 1.0 * 10.0, 1e-6);  // 0.2 m after 10 m
  const auto vs_scaled = runWheel(m, o, test::Motion{0.0, 1.02, 0.0});
  EXPECT_LT(vs_scaled.max_pos_m, 1e-6);
}

TEST(WheelOdometry, ScaleErrorOnCircleScalesTheCircle) {
  const test::Motion m{0.0, 1.0, 0.5};
  test::StreamOptions o;
  o.wheel_scale = 0.97;
  // The estimate follows a circle of radius 0.97 * 2 m: compare with that motion.
  const auto e = runWheel(m, o, test::Motion{0.0, 0.97, 0.5});
  EXPECT_LT(e.max_pos_m, 0.01);
  const auto drift = runWheel(m, o, m);
  EXPECT_GT(drift.max_pos_m, 0.05);  // 3 % of up to ~4 m chord: the error is really there
}
