#include "sim/faults/camera_faults.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace gf::sim {

void occludeImage(double fraction, cv::Mat& rgb_bgr8, cv::Mat& depth_m32f) {
  const int cols = std::clamp(static_cast<int>(std::lround(fraction * rgb_bgr8.cols)), 0,
                              rgb_bgr8.cols);
  for (int r = 0; r < rgb_bgr8.rows; ++r) {
    cv::Vec3b* p = rgb_bgr8.ptr<cv::Vec3b>(r);
    float* z = depth_m32f.empty() ? nullptr : depth_m32f.ptr<float>(r);
    for (int c = 0; c < cols; ++c) {
      // Weave: a fixed integer hash of the pixel, so the texture is glued to the lens.
      std::uint32_t h = static_cast<std::uint32_t>(r) * 73856093u ^
                        static_cast<std::uint32_t>(c) * 19349663u;
      h ^= h >> 13;
      h *= 0x5bd1e995u;
      const auto v = static_cast<unsigned char>(1 + ((h >> 7) & 3u));
      p[c] = cv::Vec3b(v, v, static_cast<unsigned char>(v + 1));
      if (z) z[c] = 0.f;
    }
  }
}

void ExposureAccumulator::add(const cv::Mat& rgb_bgr8) {
  if (n_ == 0) {
    rgb_bgr8.convertTo(sum_, CV_32FC3);
  } else {
    cv::Mat f;
    rgb_bgr8.convertTo(f, CV_32FC3);
    sum_ += f;
  }
  ++n_;
}

void ExposureAccumulator::mean(cv::Mat& rgb_bgr8) const {
  sum_.convertTo(rgb_bgr8, CV_8UC3, 1.0 / std::max(n_, 1));
}

}  // namespace gf::sim
