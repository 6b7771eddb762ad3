// CameraSensorModel: depth noise ~ z^2, range gating, darkness, determinism, edge dropout.
#include "sim/render/camera_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace gf::sim {
namespace {

CameraConfig baseConfig() {
  CameraConfig cfg;
  cfg.depth_min_m = 0.3;
  cfg.depth_max_m = 6.0;
  cfg.depth_noise_coeff = 0.002;
  cfg.rgb_noise_std = 2.0;
  cfg.exposure_gain = 1.0;
  return cfg;
}

cv::Mat flatRgb(int value) { return cv::Mat(200, 200, CV_8UC3, cv::Scalar::all(value)); }
cv::Mat flatDepth(float z) { return cv::Mat(200, 200, CV_32FC1, cv::Scalar(z)); }

// Mean and std of the valid (non-zero) depth pixels, m.
void depthStats(const cv::Mat& depth_mm, double& mean, double& stddev) {
  cv::Mat z;
  depth_mm.convertTo(z, CV_64F, 1e-3);
  cv::Scalar m, s;
  cv::meanStdDev(z, m, s, depth_mm > 0);
  mean = m[0];
  stddev = s[0];
}

TEST(CameraSensorModel, DepthNoiseStdGrowsWithZSquared) {
  CameraSensorModel model(baseConfig(), 42);
  for (float z : {1.0f, 2.0f, 4.0f}) {
    const RgbdFrame f = model.apply(0, flatRgb(128), flatDepth(z));
    ASSERT_EQ(f.depth.type(), CV_16UC1);
    double mean = 0, sd = 0;
    depthStats(f.depth, mean, sd);
    const double expected = 0.002 * z * z;
    EXPECT_NEAR(mean, z, 3 * expected / 200 + 0.001) << "z " << z;  // unbiased
    EXPECT_NEAR(sd, expected, 0.2 * expected) << "z " << z;
  }
}

TEST(CameraSensorModel, OutOfRangeDepthIsZero) {
  CameraConfig cfg = baseConfig();
  cfg.depth_noise_coeff = 0.0;
  CameraSensorModel model(cfg, 1);
  cv::Mat depth(1, 7, CV_32FC1);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float values[7] = {0.0f, 0.2f, 0.29f, 0.3f, 2.5f, 6.0f, 7.5f};
  for (int i = 0; i < 7; ++i) depth.at<float>(0, i) = values[i];
  cv::Mat rgb(1, 7, CV_8UC3, cv::Scalar::all(100));
  RgbdFrame f = model.apply(0, rgb, depth);
  EXPECT_EQ(f.depth.at<std::uint16_t>(0, 0), 0);
  EXPECT_EQ(f.depth.at<std::uint16_t>(0, 1), 0);
  EXPECT_EQ(f.depth.at<std::uint16_t>(0, 2), 0);
  EXPECT_EQ(f.depth.at<std::uint16_t>(0, 3), 300);
  EXPECT_EQ(f.depth.at<std::uint16_t>(0, 4), 2500);
  EXPECT_EQ(f.depth.at<std::uint16_t>(0, 5), 6000);
  EXPECT_EQ(f.depth.at<std::uint16_t>(0, 6), 0);
  depth.at<float>(0, 4) = nan;
  f = model.apply(0, rgb, depth);
  EXPECT_EQ(f.depth.at<std::uint16_t>(0, 4), 0);
}

TEST(CameraSensorModel, NominalExposureKeepsBrightnessWithSmallNoise) {
  CameraSensorModel model(baseConfig(), 3);
  const RgbdFrame f = model.apply(0, flatRgb(128), flatDepth(2.0f));
  ASSERT_EQ(f.rgb.type(), CV_8UC3);
  cv::Scalar mean, sd;
  cv::meanStdDev(f.rgb.reshape(1), mean, sd);
  EXPECT_NEAR(mean[0], 128.0, 0.5);
  const double expected = std::sqrt(128.0 / 100.0 + 4.0);  // shot + read noise, DN
  EXPECT_NEAR(sd[0], expected, 0.15 * expected);
}

TEST(CameraSensorModel, DarknessGivesDarkNoisyImageNotBlack) {
  CameraConfig cfg = baseConfig();
  cfg.exposure_gain = 0.05;
  CameraSensorModel dark(cfg, 5);
  const RgbdFrame f = dark.apply(0, flatRgb(128), flatDepth(2.0f));
  cv::Scalar mean, sd;
  cv::meanStdDev(f.rgb.reshape(1), mean, sd);
  EXPECT_LT(mean[0], 40.0);   // dark (auto-gain x4 cannot make up for 1/20 of the light)
  EXPECT_GT(mean[0], 10.0);   // but not black
  EXPECT_GT(sd[0], 5.0);      // grainy: read noise amplified by the gain
  EXPECT_GT(cv::countNonZero(f.rgb.reshape(1)), static_cast<int>(0.9 * 200 * 200 * 3));
  // Relative noise is much higher than at nominal exposure (SNR drop).
  CameraSensorModel bright(baseConfig(), 5);
  cv::Scalar mean_b, sd_b;
  cv::meanStdDev(bright.apply(0, flatRgb(128), flatDepth(2.0f)).rgb.reshape(1), mean_b, sd_b);
  EXPECT_GT(sd[0] / mean[0], 5.0 * sd_b[0] / mean_b[0]);
  // Depth (active IR) is unaffected by darkness.
  EXPECT_GT(cv::countNonZero(f.depth), 200 * 200 - 1);
}

TEST(CameraSensorModel, SameSeedSameOutputDifferentSeedDifferent) {
  cv::Mat rgb(60, 80, CV_8UC3), depth(60, 80, CV_32FC1);
  cv::randu(rgb, 0, 255);
  cv::randu(depth, 0.1, 8.0);
  CameraConfig cfg = baseConfig();
  cfg.depth_edge_dropout = true;
  CameraSensorModel a(cfg, 99), b(cfg, 99), c(cfg, 100);
  for (int i = 0; i < 3; ++i) {
    const RgbdFrame fa = a.apply(i, rgb, depth), fb = b.apply(i, rgb, depth);
    const RgbdFrame fc = c.apply(i, rgb, depth);
    EXPECT_EQ(fa.t_ns, i);
    EXPECT_EQ(cv::norm(fa.rgb, fb.rgb, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(fa.depth, fb.depth, cv::NORM_INF), 0.0);
    EXPECT_GT(cv::norm(fa.rgb, fc.rgb, cv::NORM_INF), 0.0);
    EXPECT_GT(cv::norm(fa.depth, fc.depth, cv::NORM_INF), 0.0);
  }
}

TEST(CameraSensorModel, EdgeDropoutOnlyAtDepthDiscontinuities) {
  cv::Mat depth = flatDepth(2.0f);
  depth(cv::Rect(100, 0, 100, 200)).setTo(4.0f);  // a step between columns 99 and 100
  CameraConfig cfg = baseConfig();
  CameraSensorModel off(cfg, 7);
  EXPECT_EQ(cv::countNonZero(off.apply(0, flatRgb(100), depth).depth), 200 * 200);
  cfg.depth_edge_dropout = true;
  CameraSensorModel on(cfg, 7);
  const cv::Mat d = on.apply(0, flatRgb(100), depth).depth;
  const int dropped_edge = 2 * 200 - cv::countNonZero(d(cv::Rect(99, 0, 2, 200)));
  EXPECT_GT(dropped_edge, 150);  // ~60 % of the 400 edge pixels
  EXPECT_LT(dropped_edge, 330);
  EXPECT_EQ(cv::countNonZero(d(cv::Rect(0, 0, 99, 200))), 99 * 200);
  EXPECT_EQ(cv::countNonZero(d(cv::Rect(101, 0, 99, 200))), 99 * 200);
}

TEST(CameraSensorModel, RejectsBadInput) {
  CameraSensorModel model(baseConfig(), 1);
  EXPECT_THROW(model.apply(0, cv::Mat(10, 10, CV_8UC1), flatDepth(1.0f)), std::invalid_argument);
  EXPECT_THROW(model.apply(0, flatRgb(1), cv::Mat(10, 10, CV_32FC1)), std::invalid_argument);
  model.setExposureGain(0.0);
  EXPECT_THROW(model.apply(0, flatRgb(1), flatDepth(1.0f)), std::invalid_argument);
}

}  // namespace
}  // namespace gf::sim
