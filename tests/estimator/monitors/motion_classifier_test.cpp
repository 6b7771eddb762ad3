#include "estimator/monitors/motion_classifier.hpp"

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

namespace gf {
namespace {

// 14 IMU samples (one 15 Hz interval at 200 Hz) with per-sample noise of the classifier's sigmas.
std::vector<ImuSample> imuInterval(const Eigen::Vector3d& acc, const Eigen::Vector3d& gyr,
                                   const MotionClassifierOptions& o, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> na(0, o.acc_sigma), ng(0, o.gyr_sigma);
  std::vector<ImuSample> v;
  for (int k = 0; k < 14; ++k) {
    ImuSample s;
    s.t_ns = toNs(k * 0.005);
    s.acc = acc + Eigen::Vector3d(na(rng), na(rng), na(rng));
    s.gyro = gyr + Eigen::Vector3d(ng(rng), ng(rng), ng(rng));
    v.push_back(s);
  }
  return v;
}

std::vector<WheelSample> wheelInterval(double v_mps) {
  std::vector<WheelSample> w;
  for (int k = 0; k < 3; ++k) {
    WheelSample s;
    s.t_ns = toNs(k * 0.0333);
    s.v_mps = v_mps;
    w.push_back(s);
  }
  return w;
}

TEST(MotionClassifier, GlrtAtRestNearSixAndLargeWhenTurningOrAccelerating) {
  MotionClassifierOptions o;
  const Eigen::Vector3d g(0.3, -0.2, 9.80);  // tilted IMU at rest
  const Eigen::Vector3d bg(0.002, -0.001, 0.003);
  double mean = 0;
  int still = 0;
  for (int s = 0; s < 200; ++s) {
    const double G = glrtStatistic(imuInterval(g, bg, o, 100 + s), bg, o);
    mean += G / 200;
    still += G < o.glrt_threshold;
  }
  const double turn = glrtStatistic(imuInterval(g, Eigen::Vector3d(0, 0, 0.3), o, 1), bg, o);
  // Vibration of +-1 m/s^2 (rough floor while driving). A constant acceleration is absorbed by
  // the mean direction (the GLRT cannot see it: hence the wheel and visual votes).
  std::vector<ImuSample> vib = imuInterval(g, bg, o, 2);
  for (std::size_t k = 0; k < vib.size(); ++k) vib[k].acc.x() += k % 2 ? 1.0 : -1.0;
  const double acc = glrtStatistic(vib, bg, o);
  const double const_acc = glrtStatistic(imuInterval(g + Eigen::Vector3d(0.8, 0, 0), bg, o, 5), bg, o);
  std::printf("GLRT: rest mean %.2f (%d/200 below beta=%.0f), turning 0.3 rad/s %.1f, vibration "
              "1 m/s^2 %.1f, constant 0.8 m/s^2 %.1f\n", mean, still, o.glrt_threshold, turn, acc, const_acc);
  EXPECT_NEAR(mean, 6.0, 1.0);
  EXPECT_EQ(still, 200);
  EXPECT_GT(turn, o.glrt_threshold);
  EXPECT_GT(acc, o.glrt_threshold);
  EXPECT_LT(const_acc, o.glrt_threshold);
  EXPECT_TRUE(std::isinf(glrtStatistic({}, bg, o)));
}

TEST(MotionClassifier, WheelDisplacementIsSignedIntegral) {
  EXPECT_NEAR(wheelDisplacement(wheelInterval(0.3)), 0.3 * 0.0666, 1e-9);
  EXPECT_NEAR(wheelDisplacement(wheelInterval(-0.3)), 0.3 * 0.0666, 1e-9);
  EXPECT_EQ(wheelDisplacement({}), 0.0);
}

TEST(MotionClassifier, TwoOfThreeVotes) {
  MotionClassifierOptions o;
  const Eigen::Vector3d g(0, 0, 9.81), z = Eigen::Vector3d::Zero();
  const auto rest = imuInterval(g, z, o, 3);
  const auto turning = imuInterval(g, Eigen::Vector3d(0, 0, 0.5), o, 4);
  // all still
  MotionVotes m = classifyMotion(rest, z, wheelInterval(0.0), 0.1, 50, o);
  EXPECT_TRUE(m.stationary);
  EXPECT_EQ(m.votes, 3);
  // suspended robot: wheels spin, IMU + vision still -> stationary
  m = classifyMotion(rest, z, wheelInterval(0.4), 0.1, 50, o);
  EXPECT_TRUE(m.stationary);
  EXPECT_FALSE(m.wheel_still);
  // constant-speed straight driving: IMU still but wheel + vision move -> moving
  m = classifyMotion(rest, z, wheelInterval(0.4), 5.0, 50, o);
  EXPECT_FALSE(m.stationary);
  // turning in place with static scene tracking lost: IMU + wheel disagree, no vision -> moving
  m = classifyMotion(turning, z, wheelInterval(0.0), 0.0, 3, o);
  EXPECT_FALSE(m.has_visual);
  EXPECT_EQ(m.available, 2);
  EXPECT_FALSE(m.stationary);
  // IMU alone decides when nothing else is available
  EXPECT_TRUE(classifyMotion(rest, z, {}, 0.0, 0, o).stationary);
  EXPECT_FALSE(classifyMotion(turning, z, {}, 0.0, 0, o).stationary);
  const nlohmann::json j = classifyMotion(rest, z, wheelInterval(0.4), 0.1, 50, o).toJson();
  EXPECT_TRUE(j.contains("glrt") && j.contains("wheel_m") && j.contains("parallax_px"));
}

TEST(MotionClassifier, StillIntervalRules) {
  MotionVotes m, raw;  // m: wheel left out (anomalous); raw: every sensor
  m.has_visual = raw.has_visual = false;
  m.imu_still = raw.imu_still = true;
  m.votes = m.available = 1;
  m.stationary = true;  // IMU alone "votes" still
  raw.has_wheel = true;
  raw.wheel_still = false;
  EXPECT_FALSE(stillInterval(m, raw, true));  // GLRT alone: no (steady drive looks the same)
  raw.wheel_still = true;
  EXPECT_TRUE(stillInterval(m, raw, true));   // raw IMU + wheels at rest, no vision: still
  raw.has_visual = m.has_visual = true;       // vision has a say (carpet pull: it sees motion)
  raw.visual_still = m.visual_still = false;
  m.stationary = false;
  EXPECT_FALSE(stillInterval(m, raw, true));
  m.stationary = true;
  EXPECT_TRUE(stillInterval(m, raw, true));   // IMU + vision agree without the wheel
  EXPECT_TRUE(stillInterval(m, m, false));    // no anomaly: the votes decide
  m.stationary = false;
  EXPECT_FALSE(stillInterval(m, m, false));
}

}  // namespace
}  // namespace gf
