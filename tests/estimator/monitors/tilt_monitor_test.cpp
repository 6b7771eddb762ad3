// Tip-over detection (estimator/monitors/tilt_monitor.hpp).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "estimator/monitors/tilt_monitor.hpp"

namespace gf {
namespace {

// Specific force of a robot at rest tilted by `deg` about its x axis (IMU = body), plus noise.
ImuSample restingAt(double t_s, double deg, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 0.05);
  const double a = deg * M_PI / 180.0;
  ImuSample s;
  s.t_ns = toNs(t_s);
  s.acc = 9.81 * Eigen::Vector3d(0, std::sin(a), std::cos(a)) + Eigen::Vector3d(n(rng), n(rng), n(rng));
  return s;
}

// Pushes 200 Hz samples from t0 to t1 at tilt `deg`; returns the first change (+1/-1) and its time.
std::pair<int, double> run(TiltMonitor& m, double t0, double t1, double deg, std::mt19937_64& rng) {
  for (double t = t0; t < t1; t += 0.005)
    if (const int c = m.push(restingAt(t, deg, rng))) return {c, t};
  return {0, -1};
}

TEST(TiltMonitor, SlopesAndBumpsAreNotATipOver) {
  std::mt19937_64 rng(1);
  TiltMonitor m(Eigen::Vector3d::UnitZ(), TiltOptions{});
  EXPECT_EQ(run(m, 0, 3, 20, rng).first, 0);  // a 20 deg ramp
  EXPECT_EQ(run(m, 3, 3.3, 80, rng).first, 0);  // 0.3 s jolt: shorter than hold_s
  EXPECT_EQ(run(m, 3.3, 5, 0, rng).first, 0);
  EXPECT_FALSE(m.tipped());
  EXPECT_LT(m.tiltDeg(), 5.0);
}

TEST(TiltMonitor, LyingOnItsSideIsReportedOnceAndUprightAgainWithHysteresis) {
  std::mt19937_64 rng(2);
  TiltMonitor m(Eigen::Vector3d::UnitZ(), TiltOptions{});
  run(m, 0, 1, 0, rng);
  const auto [c, t] = run(m, 1, 4, 88, rng);
  EXPECT_EQ(c, 1);
  EXPECT_GT(t, 1.4);  // low-pass + 0.5 s hold
  EXPECT_LT(t, 2.5);
  EXPECT_TRUE(m.tipped());
  EXPECT_EQ(run(m, t + 0.005, 6, 88, rng).first, 0);  // reported once
  EXPECT_EQ(run(m, 6, 8, 40, rng).first, 0);           // inside the hysteresis band: still tipped
  EXPECT_EQ(run(m, 8, 10, 5, rng).first, -1);
  EXPECT_FALSE(m.tipped());
}

// Regression: a first sample with a 500 m/s^2 spike (a synthetic start from rest at speed)
// seeded the low-pass and read as 76 deg of tilt for 0.8 s: a false tipped_over and reset.
TEST(TiltMonitor, ImpactsAndTumblingSamplesDoNotCount) {
  std::mt19937_64 rng(4);
  TiltMonitor m(Eigen::Vector3d::UnitZ(), TiltOptions{});
  ImuSample spike = restingAt(0, 0, rng);
  spike.acc.x() = 500;
  EXPECT_EQ(m.push(spike), 0);
  EXPECT_EQ(run(m, 0.005, 2, 0, rng).first, 0);
  EXPECT_LT(m.tiltDeg(), 5.0);
  for (double t = 2; t < 3; t += 0.005) {  // tumbling: 3 g sideways for a second
    ImuSample s = restingAt(t, 0, rng);
    s.acc.y() = 30;
    EXPECT_EQ(m.push(s), 0);
  }
  EXPECT_FALSE(m.tipped());
}

TEST(TiltMonitor, UsesTheMountingAndCanBeSwitchedOff) {
  std::mt19937_64 rng(3);
  // IMU mounted on its side: body up = IMU y. Level robot = 90 deg in IMU coordinates.
  TiltMonitor side(Eigen::Vector3d::UnitY(), TiltOptions{});
  EXPECT_EQ(run(side, 0, 3, 90, rng).first, 0);
  EXPECT_LT(side.tiltDeg(), 5.0);
  TiltOptions off;
  off.max_deg = 0;
  TiltMonitor none(Eigen::Vector3d::UnitZ(), off);
  EXPECT_EQ(run(none, 0, 3, 90, rng).first, 0);
  EXPECT_FALSE(none.tipped());
}

}  // namespace
}  // namespace gf
