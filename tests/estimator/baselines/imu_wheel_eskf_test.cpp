// ImuWheelEskf on noise-free synthetic data: tracks lines and circles, learns a gyro bias.
#include <gtest/gtest.h>

#include "estimator/baselines/imu_wheel_eskf.hpp"
#include "tests/estimator/baselines/synthetic_motion.hpp"

using namespace gf;

namespace {

test::TrajError runEskf(const test::Motion& m, const test::StreamOptions& o, ImuWheelEskf* out = nullptr) {
  const Calibration c = test::testCalibration();
  ImuWheelEskf f(c);
  const auto traj = test::run(f, test::makeStream(m, c, o));
  EXPECT_TRUE(f.initialized());
  EXPECT_GT(traj.size(), 1500u);
  if (out) *out = f;
  return test::compare(traj, m, c);
}

}  // namespace

TEST(ImuWheelEskf, StraightLine) {
  const auto e = runEskf({-1.0, 1.0, 0.0}, {});
  EXPECT_LT(e.max_pos_m, 0.05);
  EXPECT_LT(e.max_rot_rad, 0.01);
}

TEST(ImuWheelEskf, CircleFromMovingStart) {
  const auto e = runEskf({-1.0, 1.0, 0.5}, {});  // already turning at t = 0: tilt needs the centripetal correction
  EXPECT_LT(e.max_pos_m, 0.05);
  EXPECT_LT(e.max_rot_rad, 0.01);
}

TEST(ImuWheelEskf, StillStartThenCircle) {
  test::StreamOptions o;
  o.duration_s = 11.0;
  const auto e = runEskf({1.0025, 0.8, -0.6, 2.0}, o);  // 2 s speed ramp
  EXPECT_LT(e.max_pos_m, 0.05);
  // Interval-mean wheel samples during the ramp are handled (~1 mm measured).
  EXPECT_LT(e.max_pos_m, 0.01);
  EXPECT_LT(e.max_rot_rad, 1e-3);
}

TEST(ImuWheelEskf, GyroBiasConvergesWhileDriving) {
  const Calibration c = test::testCalibration();
  test::StreamOptions o;
  o.duration_s = 30.0;
  o.gyro_bias = {0.004, -0.003, 0.005};
  ImuWheelEskf f(c);
  test::run(f, test::makeStream({-1.0, 1.0, 0.5}, c, o));
  const Eigen::Vector3d err = f.state().bg - o.gyro_bias;
  EXPECT_LT(err.norm(), 0.25 * o.gyro_bias.norm()) << "bg " << f.state().bg.transpose();
  // The filter's own uncertainty shrank from its initial 0.02 rad/s.
  EXPECT_LT(std::sqrt(f.covariance().block<3, 3>(12, 12).trace() / 3.0), 0.01);
}

TEST(ImuWheelEskf, GyroBiasFromStandstill) {
  const Calibration c = test::testCalibration();
  test::StreamOptions o;
  o.duration_s = 3.0;
  o.gyro_bias = {0.01, 0.02, -0.03};
  ImuWheelEskf f(c);
  test::run(f, test::makeStream({100.0, 1.0, 0.0}, c, o));  // never moves
  EXPECT_LT((f.state().bg - o.gyro_bias).norm(), 1e-4);
  EXPECT_LT(f.state().p.norm(), 1e-3);
}
