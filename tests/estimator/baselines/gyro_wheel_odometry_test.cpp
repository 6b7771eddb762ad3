// GyroWheelOdometry on noise-free synthetic data with a tilted IMU mount and lever arm.
#include <gtest/gtest.h>

#include "estimator/baselines/gyro_wheel_odometry.hpp"
#include "tests/estimator/baselines/synthetic_motion.hpp"

using namespace gf;

TEST(GyroWheelOdometry, EstimatesBiasWhileStillThenFollowsCircle) {
  const Calibration c = test::testCalibration();
  const test::Motion m{1.0025, 1.0, 0.5};  // still for ~1 s, then a 2 m circle
  test::StreamOptions o;
  o.duration_s = 11.0;
  o.gyro_bias = {0.01, -0.02, 0.015};
  GyroWheelOdometry gw(c);
  const auto traj = test::run(gw, test::makeStream(m, c, o));
  ASSERT_TRUE(gw.started());
  EXPECT_LT((gw.gyroBias() - o.gyro_bias).norm(), 1e-12);
  ASSERT_GT(traj.size(), 250u);
  const auto e = test::compare(traj, m, c);
  EXPECT_LT(e.max_pos_m, 0.01);
  EXPECT_LT(e.max_rot_rad, 1e-3);
}

TEST(GyroWheelOdometry, MovingStartUsesGivenBias) {
  const Calibration c = test::testCalibration();
  const test::Motion m{-1.0, 1.0, -0.4};  // already driving at t = 0
  test::StreamOptions o;
  o.gyro_bias = {0.003, 0.002, -0.004};
  GyroWheelOptions opt;
  opt.gyro_bias = o.gyro_bias;
  GyroWheelOdometry gw(c, opt);
  const auto e = test::compare(test::run(gw, test::makeStream(m, c, o)), m, c);
  EXPECT_LT(e.max_pos_m, 0.01);
  EXPECT_LT(e.max_rot_rad, 1e-3);
}

TEST(GyroWheelOdometry, StraightLineAndUnknownBiasDrifts) {
  const Calibration c = test::testCalibration();
  const test::Motion m{-1.0, 1.0, 0.0};
  GyroWheelOdometry exact(c);
  EXPECT_LT(test::compare(test::run(exact, test::makeStream(m, c, {})), m, c).max_pos_m, 0.01);
  // A yaw-rate bias the odometry does not know bends the line: ~0.5 * b * v * T^2 off at the end.
  test::StreamOptions o;
  o.gyro_bias = c.T_i_o.R() * Eigen::Vector3d(0, 0, 0.01);  // 0.01 rad/s about the wheel z
  GyroWheelOdometry biased(c);
  const auto e = test::compare(test::run(biased, test::makeStream(m, c, o)), m, c);
  EXPECT_NEAR(e.final_pos_m, 0.5 * 0.01 * 1.0 * 100.0, 0.02);
}
