// Image-side effects of the camera faults, applied to the noise-free render before the
// camera sensor model (so the sensor's shot/read noise lies on top, as on a real camera).
#pragma once

#include <opencv2/core.hpp>

namespace gf::sim {

/// A dark cloth directly in front of the lens covering the left `fraction` (0..1] of the image
/// columns: near-black fixed weave texture (grey levels 1..4) in rgb_bgr8 (CV_8UC3); depth_m32f
/// (CV_32FC1) reads 0 there (closer than any depth camera's minimum range).
void occludeImage(double fraction, cv::Mat& rgb_bgr8, cv::Mat& depth_m32f);

/// Running mean of sub-frame renders over one exposure (motion blur).
class ExposureAccumulator {
 public:
  void reset() { n_ = 0; }
  void add(const cv::Mat& rgb_bgr8);
  int count() const { return n_; }
  /// The mean of the added sub-frames, rounded to CV_8UC3.
  void mean(cv::Mat& rgb_bgr8) const;

 private:
  cv::Mat sum_;  // CV_32FC3
  int n_ = 0;
};

}  // namespace gf::sim
