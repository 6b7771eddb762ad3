// Rotation-seeded KLT: a pure camera rotation is an exact homography H = K R_prev_cur^T K^-1
// between the two images; seeding KLT with it must help for a large (40 px) motion.
#include <algorithm>
#include <chrono>
#include <map>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "estimator/frontend/feature_tracker.hpp"
#include "synthetic_images.hpp"

namespace gf {
namespace {

struct RotRun {
  int tracked = 0;
  double median_err = 0;  // |uv - H uv0| over tracked features, px
  double max_err = 0;
  bool used_prediction = false;
};

Eigen::Matrix3d K() {
  const CameraIntrinsics c = test::testIntrinsics();
  Eigen::Matrix3d k;
  k << c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1;
  return k;
}

// Rotation about the camera y axis that moves the image centre by `px` pixels.
Eigen::Matrix3d yawForShift(double px) {
  return Eigen::AngleAxisd(std::atan(px / test::testIntrinsics().fx), Eigen::Vector3d::UnitY())
      .toRotationMatrix();
}

RotRun trackRotation(const TrackerOptions& opt, const Eigen::Matrix3d& R_true,
                  const Eigen::Matrix3d* R_given) {
  const CameraModel cam(test::testIntrinsics());
  FeatureTracker tr(opt, cam);
  const cv::Mat canvas = test::texturedCanvas(5);
  const Eigen::Matrix3d H = K() * R_true.transpose() * K().inverse();  // prev px -> cur px
  cv::Matx33d Hc;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Hc(r, c) = H(r, c);
  RgbdFrame f0{0, test::renderFrame(canvas, cv::Matx33d::eye()), cv::Mat()};
  RgbdFrame f1{66'000'000, test::renderFrame(canvas, Hc), cv::Mat()};
  const FrameFeatures a = tr.track(f0);
  const FrameFeatures b = tr.track(f1, R_given);
  std::map<int, cv::Point2f> uv0;
  for (const FeatureObs& o : a.features) uv0[o.id] = o.uv;
  RotRun r;
  r.tracked = b.n_tracked;
  r.used_prediction = b.used_prediction;
  std::vector<double> e;
  for (const FeatureObs& o : b.features) {
    if (o.age != 2) continue;
    const Eigen::Vector3d p = H * Eigen::Vector3d(uv0[o.id].x, uv0[o.id].y, 1.0);
    e.push_back(std::hypot(o.uv.x - p.x() / p.z(), o.uv.y - p.y() / p.z()));
  }
  std::sort(e.begin(), e.end());
  if (!e.empty()) {
    r.median_err = e[e.size() / 2];
    r.max_err = e.back();
  }
  return r;
}

TEST(GyroPrediction, CorrectRotationTracksMoreFeatures) {
  const Eigen::Matrix3d R = yawForShift(40.0);
  for (int levels : {1, 3}) {
    TrackerOptions opt;
    opt.klt_levels = levels;
    const RotRun with = trackRotation(opt, R, &R);
    const RotRun without = trackRotation(opt, R, nullptr);
    const Eigen::Matrix3d Rt = R.transpose();
    const RotRun wrong = trackRotation(opt, R, &Rt);  // inverted convention: 80 px off
    std::printf("[ gyro ] klt_levels=%d tracked: with R %d (median err %.3f, max %.3f px), "
                "without %d, with R^T %d\n", levels, with.tracked, with.median_err, with.max_err,
                without.tracked, wrong.tracked);
    EXPECT_TRUE(with.used_prediction);
    // Pure rotation is a homography, not a shift: KLT's translational window model is biased
    // by the local affine part (~0.06 at the image edge) times the corner offset (few px).
    EXPECT_LT(with.median_err, 0.25);
    EXPECT_LT(with.max_err, 1.0);
    EXPECT_GT(with.tracked, 100);
    EXPECT_GE(with.tracked, without.tracked);
    EXPECT_GT(with.tracked, wrong.tracked);
    if (levels == 1) {
      EXPECT_GT(with.tracked, without.tracked + 20);
    }
  }
}

TEST(GyroPrediction, IdentityRotationEqualsNoPrediction) {
  TrackerOptions opt;
  const Eigen::Matrix3d R = yawForShift(5.0);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const RotRun a = trackRotation(opt, R, &I), b = trackRotation(opt, R, nullptr);
  EXPECT_EQ(a.tracked, b.tracked);
  EXPECT_DOUBLE_EQ(a.max_err, b.max_err);
}

// Not a check of speed: prints the median front-end time per 640x480 frame.
TEST(FrontendTiming, MedianPerFrame) {
  const CameraModel cam(test::testIntrinsics());
  FeatureTracker tr(TrackerOptions{}, cam);
  const cv::Mat canvas = test::texturedCanvas(6);
  std::vector<RgbdFrame> frames;
  for (int k = 0; k < 40; ++k) {
    RgbdFrame f{TimeNs(k) * 66'000'000, test::renderFrame(canvas, test::rotH(0.3 * k, -4.0 * k, 1.5 * k)),
                cv::Mat(test::kH, test::kW, CV_16UC1, cv::Scalar(1500))};
    frames.push_back(f);
  }
  std::vector<double> total, trk, det;
  int tracked = 0;
  for (const RgbdFrame& f : frames) {
    const auto t0 = std::chrono::steady_clock::now();
    const FrameFeatures r = tr.track(f);
    total.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    trk.push_back(r.ms_track);
    det.push_back(r.ms_detect);
    tracked += r.n_tracked;
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  std::printf("[ timing ] 640x480, %zu frames: median total %.2f ms (track %.2f, detect %.2f), "
              "mean tracked %.1f\n", frames.size(), median(total), median(trk), median(det),
              double(tracked) / (frames.size() - 1));
  EXPECT_GT(tracked, 0);
}

}  // namespace
}  // namespace gf
