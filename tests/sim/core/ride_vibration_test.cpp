// Ride vibration: std proportional to speed, zero at rest, band-limited (no drift).
#include <cmath>

#include <gtest/gtest.h>

#include "sim/robot/ride_vibration.hpp"

namespace gf::sim {
namespace {

TEST(RideVibration, StdScalesWithSpeedAndIsZeroAtRest) {
  RideVibrationOptions opt;
  RideVibration vib(opt, 1e-3, 4);
  Eigen::Vector3d a, g, s2 = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  double max_v = 0;
  const int n = 60000;
  for (int k = 0; k < n; ++k) {
    vib.step(0.5, a, g);
    s2 += a.cwiseAbs2() / n;
    v += a * 1e-3;  // integrated: a velocity jitter, must stay bounded
    max_v = std::max(max_v, v.cwiseAbs().maxCoeff());
  }
  const Eigen::Vector3d sd = s2.cwiseSqrt();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(sd[i], 0.5 * opt.acc_per_mps[i], 0.1 * 0.5 * opt.acc_per_mps[i]);
  EXPECT_LT(max_v, 0.03);  // zero DC gain: bounded jitter (~3 mm/s std), no drift over 60 s
  vib.step(0.0, a, g);
  EXPECT_EQ(a.norm(), 0.0);
  EXPECT_EQ(g.norm(), 0.0);
}

TEST(RideVibration, SeededAndDisableable) {
  RideVibrationOptions opt;
  RideVibration a(opt, 1e-3, 9), b(opt, 1e-3, 9), c(opt, 1e-3, 10);
  Eigen::Vector3d xa, ga, xb, gb, xc, gc;
  for (int k = 0; k < 10; ++k) {
    a.step(1.0, xa, ga);
    b.step(1.0, xb, gb);
    c.step(1.0, xc, gc);
  }
  EXPECT_EQ(xa, xb);
  EXPECT_NE(xa, xc);
  opt.enabled = false;
  RideVibration off(opt, 1e-3, 9);
  off.step(1.0, xa, ga);
  EXPECT_EQ(xa.norm(), 0.0);
}

}  // namespace
}  // namespace gf::sim
