#include "estimator/monitors/wheel_anomaly.hpp"

#include <cstdio>

#include <gtest/gtest.h>

namespace gf {
namespace {

// Straight, level, constant-speed motion (v_true along IMU x) over n image intervals of 1/15 s;
// the wheel reports v_wheel. Returns the check.
WheelAnomalyCheck straight(double v_true, double v_wheel, int n_intervals, const Pose& T_i_o) {
  const Eigen::Vector3d f(0, 0, 9.81), w0 = Eigen::Vector3d::Zero();
  ImuPreintegration imu(f, w0, w0, w0, ImuNoise{});
  const int steps = 13 * n_intervals;
  const double dt = n_intervals / 15.0 / steps;
  for (int k = 0; k < steps; ++k) imu.push(dt, f, w0);
  WheelPreintegrationOptions wo;
  WheelSample s;
  s.v_mps = v_wheel;
  WheelPreintegration wheel(s, wo);
  const int wsteps = 2 * n_intervals;
  for (int k = 1; k <= wsteps; ++k) {
    s.t_ns = toNs(k * (n_intervals / 15.0) / wsteps);
    wheel.push(s);
  }
  return checkWheelAnomaly(Eigen::Quaterniond::Identity(), Eigen::Vector3d(v_true, 0, 0),
                           Eigen::Vector3d(0, 0, -9.81), imu, wheel, T_i_o, WheelAnomalyOptions{});
}

TEST(WheelAnomaly, ConsistentWheelPassesSlipIsFlagged) {
  const Pose T_i_o(Eigen::Quaterniond::Identity(), Eigen::Vector3d(-0.05, 0, -0.1));
  const WheelAnomalyCheck ok = straight(0.5, 0.5, 1, T_i_o);
  const WheelAnomalyCheck slip = straight(0.5, 0.8, 1, T_i_o);   // 0.02 m over 1/15 s
  const WheelAnomalyCheck stuck = straight(0.5, 0.0, 1, T_i_o);  // carpet pulled / blocked
  std::printf("wheel anomaly: consistent %.4f m, slip %.4f m, stuck %.4f m (threshold %.3f m)\n",
              ok.diff_m, slip.diff_m, stuck.diff_m, ok.threshold_m);
  EXPECT_LT(ok.diff_m, 1e-6);
  EXPECT_FALSE(ok.anomaly);
  EXPECT_NEAR(slip.diff_m, 0.02, 1e-6);
  EXPECT_TRUE(slip.anomaly);
  EXPECT_TRUE(stuck.anomaly);
  EXPECT_NEAR(ok.dp_imu.x(), 0.5 / 15, 1e-6);
}

TEST(WheelAnomaly, ThresholdScalesWithLongerIntervals) {
  const Pose T_i_o;
  // 0.15 m/s excess over two intervals = 0.02 m: above 0.015 m but below the scaled 0.03 m
  const WheelAnomalyCheck c = straight(0.5, 0.65, 2, T_i_o);
  EXPECT_NEAR(c.threshold_m, 0.03, 1e-6);
  EXPECT_NEAR(c.diff_m, 0.02, 1e-6);
  EXPECT_FALSE(c.anomaly);
}

}  // namespace
}  // namespace gf
