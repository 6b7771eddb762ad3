// Camera faults in the office world at 320x240: occlusion (dark cloth on the lens), darkness
// (exposure gain), motion blur (sub-frame renders over the exposure during a fast turn).
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "sim/simulator.hpp"
#include "tests/sim/core/sim_test_util.hpp"

namespace gf::sim {
namespace {

SimConfig officeConfig(double duration_s) {
  SimConfig c;
  c.world_path = test::assetPath("worlds/office.xml");
  c.robot_path = test::assetPath("robot/robot.xml");
  c.duration_s = duration_s;
  c.seed = 11;
  c.camera.width = 320;
  c.camera.height = 240;
  return c;
}

std::vector<RgbdFrame> frames(const SimConfig& c) {
  Simulator sim(c);
  std::vector<RgbdFrame> out;
  std::vector<Measurement> batch;
  while (sim.next(batch)) {
    for (Measurement& m : batch)
      if (auto* f = std::get_if<RgbdFrame>(&m)) out.push_back(*f);
    batch.clear();
  }
  return out;
}

const RgbdFrame& at(const std::vector<RgbdFrame>& fs, double t) {
  for (const RgbdFrame& f : fs)
    if (toSec(f.t_ns) >= t) return f;
  return fs.back();
}

cv::Mat grey(const RgbdFrame& f) {
  cv::Mat g;
  cv::cvtColor(f.rgb, g, cv::COLOR_BGR2GRAY);
  return g;
}

double maxMinEig(const cv::Mat& g) {
  cv::Mat e;
  cv::cornerMinEigenVal(g, e, 3, 3);
  double mx = 0;
  cv::minMaxLoc(e, nullptr, &mx);
  return mx;
}

// Temporal noise of a still camera: std of the difference of two frames / sqrt(2).
double temporalNoise(const RgbdFrame& a, const RgbdFrame& b) {
  cv::Mat d;
  cv::subtract(grey(a), grey(b), d, cv::noArray(), CV_32F);
  cv::Scalar mean, sd;
  cv::meanStdDev(d, mean, sd);
  return sd[0] / std::sqrt(2.0);
}

double laplacianVariance(const RgbdFrame& f) {
  cv::Mat l;
  cv::Laplacian(grey(f), l, CV_32F);
  cv::Scalar mean, sd;
  cv::meanStdDev(l, mean, sd);
  return sd[0] * sd[0];
}

// Variance of the second derivative along the image rows (the yaw-blur direction).
double rowCurvatureVariance(const RgbdFrame& f) {
  cv::Mat l;
  cv::Sobel(grey(f), l, CV_32F, 2, 0, 3);
  cv::Scalar mean, sd;
  cv::meanStdDev(l, mean, sd);
  return sd[0] * sd[0];
}

TEST(CameraFaults, FullOcclusionIsDarkWithoutCornersOrDepth) {
  SimConfig c = officeConfig(1.0);
  c.faults.push_back({"occlusion", 0.5, 1.0, {}});
  const auto fs = frames(c);
  const RgbdFrame& clear = at(fs, 0.3);
  const RgbdFrame& covered = at(fs, 0.7);
  const double m_clear = cv::mean(grey(clear))[0], m_cov = cv::mean(grey(covered))[0];
  // Shi-Tomasi quality level 0.01 of the clear frame's best corner.
  const double thr = 0.01 * maxMinEig(grey(clear));
  const double best_cov = maxMinEig(grey(covered));
  std::printf("occlusion: mean %.1f -> %.2f, best corner %.3g (threshold %.3g), valid depth %d\n",
              m_clear, m_cov, best_cov, thr, cv::countNonZero(covered.depth));
  EXPECT_GT(m_clear, 40);
  EXPECT_LT(m_cov, 5);
  EXPECT_LT(best_cov, thr);
  EXPECT_EQ(cv::countNonZero(covered.depth), 0);
  EXPECT_GT(cv::countNonZero(clear.depth), clear.depth.total() / 2);
}

TEST(CameraFaults, HalfOcclusionCoversLeftHalf) {
  SimConfig c = officeConfig(0.5);
  c.faults.push_back({"occlusion", 0.2, 0.5, {{"fraction", 0.5}}});
  const auto fs = frames(c);
  const cv::Mat g = grey(at(fs, 0.4));
  const double left = cv::mean(g(cv::Rect(0, 0, 160, 240)))[0];
  const double right = cv::mean(g(cv::Rect(160, 0, 160, 240)))[0];
  std::printf("occlusion 0.5: left mean %.2f, right mean %.1f\n", left, right);
  EXPECT_LT(left, 5);
  EXPECT_GT(right, 40);
}

// The camera's auto-exposure gain (up to 4x) brings part of the light back: the default gain
// 0.03 dims the image 1 / (4 * 0.03) = 8.3x; 0.02 dims it 12.5x.
TEST(CameraFaults, DarknessDefaultDimsEightfold) {
  SimConfig c = officeConfig(0.8);
  c.faults.push_back({"darkness", 0.4, 0.8, {}});
  const auto fs = frames(c);
  const double ratio = cv::mean(grey(at(fs, 0.2)))[0] / cv::mean(grey(at(fs, 0.6)))[0];
  std::printf("darkness default gain 0.03: mean drops x%.1f\n", ratio);
  EXPECT_NEAR(ratio, 1.0 / (4 * 0.03), 0.8);
}

TEST(CameraFaults, DarknessDimsTenfoldAndRaisesNoise) {
  SimConfig c = officeConfig(1.2);
  c.faults.push_back({"darkness", 0.6, 1.2, {{"gain", 0.02}}});
  const auto fs = frames(c);
  const double m_lit = cv::mean(grey(at(fs, 0.3)))[0];
  const double m_dark = cv::mean(grey(at(fs, 0.9)))[0];
  const double n_lit = temporalNoise(at(fs, 0.3), at(fs, 0.4));
  const double n_dark = temporalNoise(at(fs, 0.9), at(fs, 1.0));
  std::printf("darkness gain 0.02: mean %.1f -> %.2f (x%.1f), noise std %.2f -> %.2f\n", m_lit,
              m_dark, m_lit / m_dark, n_lit, n_dark);
  EXPECT_GE(m_lit / m_dark, 10.0);
  EXPECT_GT(n_dark, 1.2 * n_lit);
  // Restored after the window: a run whose window ended early is bright again.
  SimConfig r = officeConfig(1.0);
  r.faults.push_back({"darkness", 0.2, 0.5, {}});
  const auto fr = frames(r);
  EXPECT_NEAR(cv::mean(grey(at(fr, 0.8)))[0], m_lit, 0.15 * m_lit);
}

// A yaw turn blurs along the image rows only: the second derivative along the motion (Ixx)
// collapses, the one across it (Iyy) stays, so the isotropic Laplacian drops about 2x.
TEST(CameraFaults, MotionBlurDuringFastTurn) {
  SimConfig c = officeConfig(1.6);
  c.route.commands = {{0.0, 1.6, 0.0, 1.5}};
  SimConfig blurred = c;
  blurred.faults.push_back({"motion_blur", 1.0, 1.6, {}});
  const auto sharp = frames(c), blur = frames(blurred);
  ASSERT_EQ(sharp.size(), blur.size());
  for (double t : {1.2, 1.4}) {
    const RgbdFrame &fs = at(sharp, t), &fb = at(blur, t);
    const double lap = laplacianVariance(fs) / laplacianVariance(fb);
    const double ixx = rowCurvatureVariance(fs) / rowCurvatureVariance(fb);
    std::printf("motion_blur 30 ms at omega 1.5, t=%.1f: variance ratio Laplacian x%.1f, "
                "d2/dx2 x%.1f\n", t, lap, ixx);
    EXPECT_GE(ixx, 3.0);
    EXPECT_GE(lap, 1.5);
    EXPECT_EQ(fs.t_ns, fb.t_ns);
  }
  // Before the window the frames are the same sharp renders (same noise stream).
  EXPECT_EQ(cv::norm(at(sharp, 0.5).rgb, at(blur, 0.5).rgb, cv::NORM_L1), 0.0);
}

}  // namespace
}  // namespace gf::sim

namespace gf::sim {
namespace {

// Faults that add nothing to the model change nothing outside their windows: the stream is
// bit-identical to a run without faults.
TEST(CameraFaults, InactiveFaultsLeaveStreamBitIdentical) {
  SimConfig c = officeConfig(1.0);
  c.camera.width = 160;
  c.camera.height = 120;
  c.route.commands = {{0.2, 1.0, 0.4, 0.3}};
  SimConfig f = c;
  for (const char* type : {"wheel_slip", "occlusion", "darkness", "motion_blur", "gnss_nlos"}) {
    f.faults.push_back({type, 5.0, 6.0, {}});
  }
  Simulator a(c), b(f);
  const auto sa = test::runAll(a), sb = test::runAll(b);
  ASSERT_EQ(sa.all.size(), sb.all.size());
  int frames = 0;
  for (std::size_t k = 0; k < sa.all.size(); ++k) {
    ASSERT_EQ(timeOf(sa.all[k]), timeOf(sb.all[k]));
    if (auto* fa = std::get_if<RgbdFrame>(&sa.all[k])) {
      const auto& fb = std::get<RgbdFrame>(sb.all[k]);
      EXPECT_EQ(cv::norm(fa->rgb, fb.rgb, cv::NORM_L1), 0.0);
      EXPECT_EQ(cv::norm(fa->depth, fb.depth, cv::NORM_L1), 0.0);
      ++frames;
    }
  }
  EXPECT_GT(frames, 10);
  ASSERT_EQ(sa.wheel.size(), sb.wheel.size());
  for (std::size_t k = 0; k < sa.wheel.size(); ++k) EXPECT_EQ(sa.wheel[k].v_mps, sb.wheel[k].v_mps);
  for (std::size_t k = 0; k < sa.imu.size(); ++k) EXPECT_EQ(sa.imu[k].acc, sb.imu[k].acc);
  EXPECT_EQ(a.truth().back().T_w_b.p, b.truth().back().T_w_b.p);
}

}  // namespace
}  // namespace gf::sim
