// Image quality reported by the tracker (FrameFeatures::mean_intensity): the mean gray level
// of the image as delivered (before CLAHE), used by the wheel-dynamic init's darkness test.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "estimator/frontend/feature_tracker.hpp"
#include "synthetic_images.hpp"

namespace gf {
namespace {

RgbdFrame frameOf(const cv::Mat& rgb, TimeNs t) {
  RgbdFrame f;
  f.t_ns = t;
  f.rgb = rgb;
  f.depth = cv::Mat(rgb.size(), CV_16UC1, cv::Scalar(2000));
  return f;
}

TEST(ImageQuality, MeanIntensityOfBgrAndGrayBeforeEqualization) {
  const CameraModel cam(test::testIntrinsics());
  TrackerOptions opt;
  opt.equalize = true;  // CLAHE must not change the reported level
  FeatureTracker tr(opt, cam);
  // BGR (10, 20, 200): gray = 0.114*10 + 0.587*20 + 0.299*200 = 72.68
  const cv::Mat bgr(test::kH, test::kW, CV_8UC3, cv::Scalar(10, 20, 200));
  EXPECT_NEAR(tr.track(frameOf(bgr, 0)).mean_intensity, 72.68, 0.05);
  const cv::Mat img = test::renderFrame(test::texturedCanvas(7), test::shiftH(0, 0));
  cv::Mat gray = img;
  if (img.channels() == 3) cv::cvtColor(img, gray, cv::COLOR_BGR2GRAY);
  const cv::Mat dark = gray * 0.1;  // lights dimmed to 10 %
  const double m_full = cv::mean(gray)[0];
  const double got = tr.track(frameOf(dark, 66'666'667)).mean_intensity;
  EXPECT_NEAR(got, cv::mean(dark)[0], 1e-6);
  EXPECT_LT(got, 0.15 * m_full);
}

TEST(ImageQuality, UnknownWithoutImage) {
  const FrameFeatures ff;
  EXPECT_LT(ff.mean_intensity, 0.0);
}

}  // namespace
}  // namespace gf
