// IMU model without MuJoCo: noise statistics, bias draws, low-pass, exact resampling.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "sim/sensors/imu_model.hpp"

namespace gf::sim {
namespace {

// Feeds a constant true signal at 1 kHz for duration_s; returns the output.
std::vector<ImuSample> runConstant(const ImuConfig& cfg, std::uint64_t seed, double duration_s) {
  ImuModel imu(cfg, 1e-3, seed);
  std::vector<ImuSample> out;
  const Eigen::Vector3d acc(0.1, -0.2, 9.81), gyr(0.01, 0.02, -0.03);
  for (int k = 0; k <= static_cast<int>(duration_s * 1000); ++k) {
    imu.addTrueSample(static_cast<TimeNs>(k) * 1000000, acc, gyr, out);
  }
  return out;
}

double stdOf(const std::vector<ImuSample>& v, bool acc, int axis) {
  double m = 0, s = 0;
  for (const ImuSample& x : v) m += acc ? x.acc[axis] : x.gyro[axis];
  m /= v.size();
  for (const ImuSample& x : v) s += std::pow((acc ? x.acc[axis] : x.gyro[axis]) - m, 2);
  return std::sqrt(s / (v.size() - 1));
}

TEST(ImuModel, WhiteNoiseStdIsDensityTimesSqrtRate) {
  ImuConfig cfg;
  cfg.acc_w = cfg.gyr_w = 0;
  const auto out = runConstant(cfg, 3, 50.0);
  ASSERT_EQ(out.size(), 10001u);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(stdOf(out, true, a), cfg.acc_n * std::sqrt(200.0), 0.03 * cfg.acc_n * 14.14);
    EXPECT_NEAR(stdOf(out, false, a), cfg.gyr_n * std::sqrt(200.0), 0.03 * cfg.gyr_n * 14.14);
  }
}

TEST(ImuModel, InitialBiasDrawnWithinBoundsAndSeeded) {
  ImuConfig cfg;
  ImuModel a(cfg, 1e-3, 11), b(cfg, 1e-3, 11), c(cfg, 1e-3, 12);
  EXPECT_EQ(a.initialAccBias(), b.initialAccBias());
  EXPECT_EQ(a.initialGyrBias(), b.initialGyrBias());
  EXPECT_NE(a.initialAccBias(), c.initialAccBias());
  EXPECT_LE(a.initialAccBias().cwiseAbs().maxCoeff(), cfg.acc_bias_init);
  EXPECT_LE(a.initialGyrBias().cwiseAbs().maxCoeff(), cfg.gyr_bias_init);
  EXPECT_GT(a.initialAccBias().norm(), 0.0);
}

TEST(ImuModel, BiasRandomWalkGrowsLikeSqrtTime) {
  // Many independent seeds: the bias after T seconds has std acc_w * sqrt(T).
  ImuConfig cfg;
  cfg.acc_n = cfg.gyr_n = 0;
  cfg.acc_bias_init = cfg.gyr_bias_init = 0;
  cfg.acc_w = 0.01;
  double s2 = 0;
  const int n = 200;
  for (int seed = 0; seed < n; ++seed) {
    ImuModel imu(cfg, 1e-3, seed);
    std::vector<ImuSample> out;
    for (int k = 0; k <= 1000; ++k) imu.addTrueSample(k * 1000000LL, {}, {}, out);
    s2 += imu.accBias().squaredNorm() / 3.0;
  }
  EXPECT_NEAR(std::sqrt(s2 / n), 0.01 * std::sqrt(1.0), 0.0015);
}

TEST(ImuModel, ExactNominalTimestampsAndInterpolation) {
  ImuConfig cfg;
  cfg.rate_hz = 300;  // not a divisor of the 1 kHz physics rate
  cfg.acc_n = cfg.gyr_n = cfg.acc_w = cfg.gyr_w = 0;
  cfg.acc_bias_init = cfg.gyr_bias_init = 0;
  cfg.lowpass_hz = 0;  // pass-through: a ramp is reproduced exactly by interpolation
  ImuModel imu(cfg, 1e-3, 1);
  std::vector<ImuSample> out;
  for (int k = 0; k <= 1000; ++k) {
    imu.addTrueSample(k * 1000000LL, Eigen::Vector3d(k * 1e-3, 0, 0), {}, out);
  }
  ASSERT_EQ(out.size(), 301u);
  for (std::size_t j = 0; j < out.size(); ++j) {
    EXPECT_EQ(out[j].t_ns, toNs(j / 300.0));
    EXPECT_NEAR(out[j].acc.x(), toSec(out[j].t_ns), 1e-9);
  }
}

TEST(ImuModel, LowPassKeepsDcAndAttenuatesHighFrequency) {
  Butterworth2 lp(50, 1000);
  double peak = 0;
  for (int k = 0; k < 2000; ++k) {
    const double x = 1.0 + std::sin(2 * M_PI * 250 * k * 1e-3);
    const double y = lp.filter(Eigen::Vector3d::Constant(x)).x();
    if (k > 1000) peak = std::max(peak, std::abs(y - 1.0));
  }
  // Second order at 5x the cutoff (pre-warped bilinear): < 4 % amplitude left.
  EXPECT_LT(peak, 0.04);
  EXPECT_GT(peak, 0.0);
  Butterworth2 dc(50, 1000);
  EXPECT_NEAR(dc.filter(Eigen::Vector3d::Constant(9.81)).z(), 9.81, 1e-12);  // steady start
}

}  // namespace
}  // namespace gf::sim
