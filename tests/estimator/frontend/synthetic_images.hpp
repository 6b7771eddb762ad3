// Synthetic test images for the front-end tests: a textured canvas of random rectangles and
// exact image-space warps of it (homographies: translation, rotation, pure camera rotation).
// The canvas is rendered kSuper times finer than the frames, warped at that resolution and
// area-averaged down, so a frame is the box-filtered continuous image: translations by
// multiples of 1/kSuper px are exact, other warps carry only a 1/kSuper-scale resampling error.
#pragma once

#include <random>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "estimator/types/calibration.hpp"

namespace gf::test {

constexpr int kW = 640, kH = 480;
constexpr int kSuper = 4;                 // supersampling factor of the canvas
constexpr int kCanvasW = 1280, kCanvasH = 1040;  // canvas size in frame pixels
constexpr double kX0 = 320, kY0 = 280;    // canvas position of the reference frame's pixel (0,0)

/// Pinhole intrinsics of the test camera (no distortion).
inline CameraIntrinsics testIntrinsics() {
  CameraIntrinsics c;
  c.width = kW;
  c.height = kH;
  c.fx = c.fy = 460.0;
  c.cx = (kW - 1) / 2.0;
  c.cy = (kH - 1) / 2.0;
  return c;
}

/// Grey canvas (kSuper x finer) of random rectangles, blurred by sigma = 1 frame px.
inline cv::Mat texturedCanvas(std::uint64_t seed, int n = 900) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> ux(0, kCanvasW - 1), uy(0, kCanvasH - 1), us(8, 60), uc(0, 255);
  cv::Mat img(kCanvasH * kSuper, kCanvasW * kSuper, CV_8UC1, cv::Scalar(128));
  for (int i = 0; i < n; ++i) {
    const cv::Point p(ux(rng) * kSuper, uy(rng) * kSuper);
    const cv::Point q = p + cv::Point(us(rng) * kSuper, us(rng) * kSuper);
    cv::rectangle(img, p, q, cv::Scalar(uc(rng)), cv::FILLED);
  }
  cv::GaussianBlur(img, img, cv::Size(0, 0), 1.0 * kSuper);
  return img;
}

/// Translation by (tx, ty) px (content moves by +t).
inline cv::Matx33d shiftH(double tx, double ty) { return cv::Matx33d(1, 0, tx, 0, 1, ty, 0, 0, 1); }

/// Rotation by `deg` degrees about the image centre, then translation by (tx, ty) px.
inline cv::Matx33d rotH(double deg, double tx = 0, double ty = 0) {
  const double a = deg * CV_PI / 180.0, c = std::cos(a), s = std::sin(a);
  const double cx = (kW - 1) / 2.0, cy = (kH - 1) / 2.0;
  return cv::Matx33d(c, -s, cx - c * cx + s * cy + tx, s, c, cy - s * cx - c * cy + ty, 0, 0, 1);
}

inline cv::Point2f applyH(const cv::Matx33d& H, const cv::Point2f& p) {
  const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1.0);
  return cv::Point2f(static_cast<float>(q[0] / q[2]), static_cast<float>(q[1] / q[2]));
}

/// BGR frame related to the reference frame by H (reference px -> this frame's px):
/// frame(H x) = reference(x), reference(x) = canvas(x + (kX0, kY0)).
inline cv::Mat renderFrame(const cv::Mat& canvas, const cv::Matx33d& H) {
  const double o = (kSuper - 1) / 2.0;  // fine-pixel centre of coarse pixel 0
  const cv::Matx33d D(kSuper, 0, o, 0, kSuper, o, 0, 0, 1);   // coarse px -> fine px
  const cv::Matx33d Tinv(1, 0, -kX0, 0, 1, -kY0, 0, 0, 1);     // canvas px -> reference px
  const cv::Matx33d M = D * H * Tinv * D.inv();                // fine canvas -> fine frame
  cv::Mat fine, gray, bgr;
  cv::warpPerspective(canvas, fine, cv::Mat(M), cv::Size(kW * kSuper, kH * kSuper),
                      cv::INTER_LINEAR, cv::BORDER_REFLECT);
  cv::resize(fine, gray, cv::Size(kW, kH), 0, 0, cv::INTER_AREA);
  cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

}  // namespace gf::test
