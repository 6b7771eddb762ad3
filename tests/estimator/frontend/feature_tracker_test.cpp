#include "estimator/frontend/feature_tracker.hpp"

#include <algorithm>
#include <map>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "synthetic_images.hpp"

namespace gf {
namespace {

using test::applyH;
using test::kH;
using test::kW;

RgbdFrame frame(const cv::Mat& rgb, TimeNs t, std::uint16_t depth_mm = 2000) {
  RgbdFrame f;
  f.t_ns = t;
  f.rgb = rgb;
  f.depth = cv::Mat(rgb.size(), CV_16UC1, cv::Scalar(depth_mm));
  return f;
}

double dist(const cv::Point2f& a, const cv::Point2f& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Tracks a reference frame into the frame H(x). `inner` holds |uv - H(uv0)| of the tracked
// features whose 21x21 KLT window lies inside both images (>= 11 px from the edges; nearer,
// the window sees content missing from the other image); max_all is over every tracked one.
struct WarpResult {
  int tracked = 0;
  std::vector<double> inner;  // sorted ascending, px
  double max_all = 0;
  bool ids_persist = true;
  double quantile(double q) const { return inner.at(static_cast<std::size_t>(q * (inner.size() - 1))); }
  double fractionBelow(double px) const {
    return double(std::lower_bound(inner.begin(), inner.end(), px) - inner.begin()) / inner.size();
  }
};

WarpResult trackWarp(const TrackerOptions& opt, const cv::Matx33d& H) {
  const CameraModel cam(test::testIntrinsics());
  FeatureTracker tr(opt, cam);
  const cv::Mat canvas = test::texturedCanvas(1);
  const FrameFeatures f0 = tr.track(frame(test::renderFrame(canvas, test::shiftH(0, 0)), 0));
  const FrameFeatures f1 = tr.track(frame(test::renderFrame(canvas, H), 66'000'000));
  std::map<int, cv::Point2f> uv0;
  for (const FeatureObs& o : f0.features) uv0[o.id] = o.uv;
  WarpResult r;
  for (const FeatureObs& o : f1.features) {
    if (o.age == 1) continue;
    ++r.tracked;
    r.ids_persist = r.ids_persist && uv0.count(o.id) == 1 && o.age == 2;
    if (!uv0.count(o.id)) continue;
    const double e = dist(o.uv, applyH(H, uv0[o.id]));
    r.max_all = std::max(r.max_all, e);
    if (cam.inImage(o.uv, 11.0) && cam.inImage(uv0[o.id], 11.0)) r.inner.push_back(e);
  }
  std::sort(r.inner.begin(), r.inner.end());
  EXPECT_EQ(r.tracked, f1.n_tracked);
  EXPECT_GT(r.inner.size(), 50u);
  std::printf("[ warp ] %d tracked; inner: median %.4f, 98%% %.4f, max %.4f px, %.1f%% < 0.1 px; "
              "all: max %.3f px\n", r.tracked, r.quantile(0.5), r.quantile(0.98), r.inner.back(),
              100.0 * r.fractionBelow(0.1), r.max_all);
  return r;
}

TEST(FeatureTracker, FirstFrameCountAndSpacing) {
  const CameraModel cam(test::testIntrinsics());
  FeatureTracker tr(TrackerOptions{}, cam);
  const FrameFeatures f = tr.track(frame(test::renderFrame(test::texturedCanvas(1), test::shiftH(0, 0)), 0));
  EXPECT_GT(f.features.size(), 100u);
  EXPECT_LE(f.features.size(), 150u);
  EXPECT_EQ(f.n_new, static_cast<int>(f.features.size()));
  EXPECT_EQ(f.n_tracked, 0);
  double dmin = 1e9;
  for (std::size_t i = 0; i < f.features.size(); ++i) {
    EXPECT_TRUE(cam.inImage(f.features[i].uv, 1.0));
    EXPECT_EQ(f.features[i].age, 1);
    for (std::size_t j = i + 1; j < f.features.size(); ++j)
      dmin = std::min(dmin, double(dist(f.features[i].uv, f.features[j].uv)));
  }
  EXPECT_GE(dmin, 30.0);
}

// A plain wall with sensor noise (grey 128, noise std 2): the quality level is relative to the
// best corner, so without the absolute floor the noise itself yields corners; with it, none.
// A textured view keeps (almost) all of its corners.
TEST(FeatureTracker, ScoreFloorRejectsImageNoiseCorners) {
  const CameraModel cam(test::testIntrinsics());
  cv::Mat noise(kH, kW, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::Mat n(kH, kW, CV_16SC3);
  cv::theRNG().state = 7;
  cv::randn(n, 0, 2.0);
  cv::Mat plain;
  noise.convertTo(plain, CV_16SC3);
  plain += n;
  plain.convertTo(plain, CV_8UC3);
  TrackerOptions off, on;
  off.min_eigen = 0;
  on.min_eigen = 3e-4;
  const auto count = [&](const TrackerOptions& o, const cv::Mat& img) {
    FeatureTracker tr(o, cam);
    return tr.track(frame(img, 0)).features.size();
  };
  const cv::Mat textured = test::renderFrame(test::texturedCanvas(1), test::shiftH(0, 0));
  const std::size_t plain_off = count(off, plain), plain_on = count(on, plain);
  const std::size_t tex_off = count(off, textured), tex_on = count(on, textured);
  std::printf("[ floor ] noise-only wall: %zu corners without the floor, %zu with; textured: %zu, %zu\n",
              plain_off, plain_on, tex_off, tex_on);
  EXPECT_GT(plain_off, 50u);
  EXPECT_EQ(plain_on, 0u);
  EXPECT_GE(tex_on, tex_off * 9 / 10);
}

// Integer shifts are exact copies: every inner track within 0.1 px. Sub-pixel shifts (exact
// box-filtered renderings) carry KLT's interpolation bias: >= 98 % within 0.1 px.
TEST(FeatureTracker, IntegerAndSubpixelTranslation) {
  for (const auto& t : {cv::Point2d(7, -4), cv::Point2d(-20, 13)}) {
    const WarpResult r = trackWarp(TrackerOptions{}, test::shiftH(t.x, t.y));
    EXPECT_GT(r.tracked, 100) << t;
    EXPECT_LT(r.inner.back(), 0.1) << t;
    EXPECT_LT(r.max_all, 1.0) << t;
    EXPECT_TRUE(r.ids_persist) << t;
  }
  for (const auto& t : {cv::Point2d(3.5, 2.25), cv::Point2d(-12.25, 6.75), cv::Point2d(1.3, -0.7)}) {
    const WarpResult r = trackWarp(TrackerOptions{}, test::shiftH(t.x, t.y));
    EXPECT_GT(r.tracked, 100) << t;
    EXPECT_LT(r.quantile(0.5), 0.03) << t;
    EXPECT_GE(r.fractionBelow(0.1), 0.98) << t;
    EXPECT_LT(r.max_all, 1.0) << t;
    EXPECT_TRUE(r.ids_persist) << t;
  }
}

// Rotation about the image centre. KLT fits a translation to the window; a corner's gradient
// mass sits a few px off the corner, so a rotation by a biases the track by about a * offset
// (2 deg * 6 px = 0.2 px). 0.5 deg: most tracks within 0.1 px; 2 deg: within the bias bound.
TEST(FeatureTracker, SmallRotation) {
  const WarpResult r = trackWarp(TrackerOptions{}, test::rotH(0.5, 1.5, -1.0));
  EXPECT_GT(r.tracked, 100);
  EXPECT_LT(r.quantile(0.5), 0.06);
  EXPECT_GE(r.fractionBelow(0.1), 0.9);
  EXPECT_LT(r.max_all, 1.0);
  EXPECT_TRUE(r.ids_persist);
  const WarpResult r2 = trackWarp(TrackerOptions{}, test::rotH(2.0, 1.5, -1.0));
  EXPECT_GT(r2.tracked, 100);
  EXPECT_LT(r2.quantile(0.5), 0.3);
  EXPECT_LT(r2.max_all, 1.0);
  EXPECT_TRUE(r2.ids_persist);
}

TEST(FeatureTracker, NewFeaturesKeepDistanceAndCapHolds) {
  const CameraModel cam(test::testIntrinsics());
  FeatureTracker tr(TrackerOptions{}, cam);
  const cv::Mat canvas = test::texturedCanvas(2);
  for (int k = 0; k < 6; ++k) {
    const FrameFeatures f = tr.track(frame(test::renderFrame(canvas, test::shiftH(-15.0 * k, 4.0 * k)), TimeNs(k) * 66'000'000));
    ASSERT_LE(f.features.size(), 150u);
    EXPECT_EQ(f.n_tracked + f.n_new, static_cast<int>(f.features.size()));
    for (const FeatureObs& n : f.features) {
      if (n.age != 1) continue;
      for (const FeatureObs& o : f.features) {
        if (o.id != n.id) {
          EXPECT_GE(dist(n.uv, o.uv), 30.0) << "frame " << k;
        }
      }
    }
    if (k > 0) {
      EXPECT_GT(f.n_tracked, 80) << k;
    }
  }
}

// A 200x160 block of the second frame gets a different texture: forward KLT finds something
// there, the round trip does not come back.
TEST(FeatureTracker, FlowBackRejectsWrongCorrespondences) {
  const cv::Matx33d A = test::shiftH(4, 3);
  auto run = [&](bool flow_back, bool ransac, int& wrong, int& rejected) {
    TrackerOptions opt;
    opt.flow_back = flow_back;
    opt.ransac = ransac;
    const CameraModel cam(test::testIntrinsics());
    FeatureTracker tr(opt, cam);
    const cv::Mat canvas = test::texturedCanvas(3);
    const FrameFeatures f0 = tr.track(frame(test::renderFrame(canvas, test::shiftH(0, 0)), 0));
    cv::Mat img1 = test::renderFrame(canvas, A);
    const cv::Rect region(220, 160, 200, 160);
    test::renderFrame(test::texturedCanvas(99), A)(region).copyTo(img1(region));
    const FrameFeatures f1 = tr.track(frame(img1, 66'000'000));
    std::map<int, cv::Point2f> uv0;
    for (const FeatureObs& o : f0.features) uv0[o.id] = o.uv;
    wrong = 0;
    for (const FeatureObs& o : f1.features)
      if (o.age == 2 && dist(o.uv, applyH(A, uv0[o.id])) > 1.0) ++wrong;
    rejected = f1.n_rejected_flowback;
  };
  int wrong_on = 0, rej_on = 0, wrong_off = 0, rej_off = 0, wrong_all = 0, rej_all = 0;
  run(true, false, wrong_on, rej_on);
  run(false, false, wrong_off, rej_off);
  run(true, true, wrong_all, rej_all);
  std::printf("[ flowback ] wrong tracks: %d without the check, %d with (%d rejected), %d with "
              "flow-back + RANSAC\n", wrong_off, wrong_on, rej_on, wrong_all);
  EXPECT_GE(wrong_off, 5);  // without the check wrong tracks survive
  EXPECT_EQ(rej_off, 0);
  EXPECT_GT(rej_on, 0);
  // A wrong match can be consistent both ways by chance (similar blurred corners): rare.
  EXPECT_LE(wrong_on, std::max(1, wrong_off / 4));
  EXPECT_EQ(wrong_all, 0);
}

TEST(FeatureTracker, DepthAssociation) {
  const CameraModel cam(test::testIntrinsics());
  FeatureTracker tr(TrackerOptions{}, cam);
  const cv::Mat img = test::renderFrame(test::texturedCanvas(1), test::shiftH(0, 0));
  FrameFeatures f = tr.track(frame(img, 0, 2500));
  ASSERT_FALSE(f.features.empty());
  for (const FeatureObs& o : f.features) EXPECT_DOUBLE_EQ(o.depth_m, 2.5);
  f = tr.track(frame(img, 1, 6500));  // beyond depth_max_m = 6
  for (const FeatureObs& o : f.features) EXPECT_EQ(o.depth_m, 0.0);
  f = tr.track(frame(img, 2, 200));   // below depth_min_m = 0.3
  for (const FeatureObs& o : f.features) EXPECT_EQ(o.depth_m, 0.0);
  RgbdFrame nodepth = frame(img, 3);
  nodepth.depth = cv::Mat();
  f = tr.track(nodepth);
  for (const FeatureObs& o : f.features) EXPECT_EQ(o.depth_m, 0.0);
}

TEST(FeatureTracker, NormalizedVelocityAndXy1) {
  const CameraModel cam(test::testIntrinsics());
  FeatureTracker tr(TrackerOptions{}, cam);
  const cv::Mat canvas = test::texturedCanvas(1);
  tr.track(frame(test::renderFrame(canvas, test::shiftH(0, 0)), 1'000'000'000));
  const FrameFeatures f = tr.track(frame(test::renderFrame(canvas, test::shiftH(4, -2)), 1'100'000'000));
  ASSERT_GT(f.n_tracked, 50);
  for (const FeatureObs& o : f.features) {
    const Eigen::Vector3d ref = cam.unproject(Eigen::Vector2d(o.uv.x, o.uv.y));
    EXPECT_NEAR((o.xy1 - ref).norm(), 0.0, 1e-12);
    if (!cam.inImage(o.uv, 11.0)) continue;  // edge tracks are less accurate
    if (o.age == 1) {
      EXPECT_EQ(o.vel.norm(), 0.0);
      continue;
    }
    EXPECT_NEAR(o.vel.x(), 4.0 / 460.0 / 0.1, 2e-3);  // 1/s
    EXPECT_NEAR(o.vel.y(), -2.0 / 460.0 / 0.1, 2e-3);
  }
}

TEST(FeatureTracker, ResetKeepsIdsUniqueAndDeterministic) {
  const CameraModel cam(test::testIntrinsics());
  const cv::Mat canvas = test::texturedCanvas(4);
  auto runSeq = [&](FeatureTracker& tr) {
    std::vector<FrameFeatures> out;
    out.reserve(4);
    for (int k = 0; k < 4; ++k)
      out.push_back(tr.track(frame(test::renderFrame(canvas, test::rotH(0.7 * k, 3.0 * k, -k)), TimeNs(k) * 66'000'000)));
    return out;
  };
  FeatureTracker a(TrackerOptions{}, cam), b(TrackerOptions{}, cam);
  const auto ra = runSeq(a), rb = runSeq(b);
  for (std::size_t k = 0; k < ra.size(); ++k) {
    ASSERT_EQ(ra[k].features.size(), rb[k].features.size());
    for (std::size_t i = 0; i < ra[k].features.size(); ++i) {
      EXPECT_EQ(ra[k].features[i].id, rb[k].features[i].id);
      EXPECT_EQ(ra[k].features[i].uv, rb[k].features[i].uv);
    }
  }
  int max_id = -1;
  for (const FeatureObs& o : ra.back().features) max_id = std::max(max_id, o.id);
  a.reset();
  const FrameFeatures f = a.track(frame(test::renderFrame(canvas, test::shiftH(0, 0)), 0));
  EXPECT_EQ(f.n_tracked, 0);
  for (const FeatureObs& o : f.features) EXPECT_GT(o.id, max_id);
}

TEST(FeatureTracker, RejectsWrongFrameFormat) {
  const CameraModel cam(test::testIntrinsics());
  FeatureTracker tr(TrackerOptions{}, cam);
  RgbdFrame f;
  f.rgb = cv::Mat(100, 100, CV_8UC3, cv::Scalar(0));
  EXPECT_THROW(tr.track(f), std::invalid_argument);
  f.rgb = cv::Mat(kH, kW, CV_8UC3, cv::Scalar(0));
  f.depth = cv::Mat(kH, kW, CV_32FC1, cv::Scalar(0));
  EXPECT_THROW(tr.track(f), std::invalid_argument);
  TrackerOptions bad;
  bad.klt_window = 20;
  EXPECT_THROW(FeatureTracker(bad, cam), std::invalid_argument);
}

}  // namespace
}  // namespace gf
