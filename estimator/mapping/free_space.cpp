#include "estimator/mapping/free_space.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace gf {
namespace {

cv::Mat minPool(const cv::Mat& depth_mm, int s, float no_return_mm) {
  const int cols = (depth_mm.cols + s - 1) / s, rows = (depth_mm.rows + s - 1) / s;
  cv::Mat pooled(rows, cols, CV_32FC1, cv::Scalar(0));
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      float m = 1e9f;
      bool hole = false;
      for (int v = j * s; v < std::min((j + 1) * s, depth_mm.rows) && !hole; ++v)
        for (int u = i * s; u < std::min((i + 1) * s, depth_mm.cols); ++u) {
          const std::uint16_t d = depth_mm.at<std::uint16_t>(v, u);
          if (d == 0 && no_return_mm <= 0) { hole = true; break; }
          m = std::min(m, d == 0 ? no_return_mm : static_cast<float>(d));
        }
      pooled.at<float>(j, i) = hole ? 0.f : m * 1e-3f;
    }
  return pooled;
}

struct CarveContext {
  Eigen::Matrix3f R_c_w;
  Eigen::Vector3f t_c_w;
  float fx, fy, cx, cy, inv_stride, zmin, margin, ratio;
  const cv::Mat* depth;  // carvingDepth()
};

// True when the voxel mean p_w lies clearly in front of the measured surface.
bool seenThrough(const CarveContext& c, const Eigen::Vector3f& p_w) {
  const Eigen::Vector3f p = c.R_c_w * p_w + c.t_c_w;
  if (p.z() <= c.zmin) return false;
  const float u = c.fx * p.x() / p.z() + c.cx, v = c.fy * p.y() / p.z() + c.cy;
  const int i = static_cast<int>(std::floor((u + 0.5f) * c.inv_stride));
  const int j = static_cast<int>(std::floor((v + 0.5f) * c.inv_stride));
  if (i < 0 || j < 0 || i >= c.depth->cols || j >= c.depth->rows) return false;
  const float d = c.depth->at<float>(j, i);
  return d > 0 && d > p.z() * (1 + c.ratio) + c.margin;
}

// False when no voxel of the block can project into the image in front of the farthest depth.
bool blockVisible(const CarveContext& c, const Eigen::Vector3f& centre_w, float radius, float dmax,
                  int width, int height) {
  const Eigen::Vector3f p = c.R_c_w * centre_w + c.t_c_w;
  if (p.z() + radius <= c.zmin || p.z() - radius > dmax) return false;
  if (p.z() - radius <= 0.05f) return true;  // close to the camera: test each voxel
  const float pr = radius * std::max(c.fx, c.fy) / (p.z() - radius);
  const float u = c.fx * p.x() / p.z() + c.cx, v = c.fy * p.y() / p.z() + c.cy;
  return u > -pr && v > -pr && u < width + pr && v < height + pr;
}

}  // namespace

cv::Mat carvingDepth(const cv::Mat& depth_mm, int stride, float no_return_m) {
  const cv::Mat pooled = minPool(depth_mm, stride, no_return_m * 1e3f);
  cv::Mat out(pooled.size(), CV_32FC1, cv::Scalar(0));
  for (int j = 0; j < pooled.rows; ++j)
    for (int i = 0; i < pooled.cols; ++i) {
      float m = 1e9f;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int jj = std::clamp(j + dj, 0, pooled.rows - 1), ii = std::clamp(i + di, 0, pooled.cols - 1);
          const float d = pooled.at<float>(jj, ii);
          m = d <= 0 ? 0.f : std::min(m, d);
          if (m == 0.f) break;
        }
      out.at<float>(j, i) = m >= 1e9f ? 0.f : m;
    }
  return out;
}

cv::Mat carvingDepth(const cv::Mat& depth_mm, const CameraModel& cam, const MapOptions& o) {
  const float no_return = o.carve_no_return ? static_cast<float>(cam.intrinsics().depth_max_m) : 0.f;
  return carvingDepth(depth_mm, o.carve_stride, no_return);
}

std::size_t carveFreeSpace(VoxelMap& map, const cv::Mat& depth, const CameraModel& cam,
                           const Pose& T_w_c, const MapOptions& o) {
  double dmax = 0;
  cv::minMaxLoc(depth, nullptr, &dmax);
  if (dmax <= 0) return 0;
  const Pose T_c_w = T_w_c.inverse();
  CarveContext c{T_c_w.R().cast<float>(), T_c_w.p.cast<float>(),
                 static_cast<float>(cam.fx()), static_cast<float>(cam.fy()),
                 static_cast<float>(cam.cx()), static_cast<float>(cam.cy()),
                 1.0f / static_cast<float>(o.carve_stride), static_cast<float>(o.depth_min_m),
                 static_cast<float>(o.carve_margin_m), static_cast<float>(o.carve_depth_ratio), &depth};
  const float radius = static_cast<float>(0.5 * std::sqrt(3.0) * VoxelMap::kBlock * map.voxelSize());
  std::size_t n = 0;
  for (auto& [key, blk] : map.blocks()) {
    if (!blockVisible(c, blk.centre, radius, static_cast<float>(dmax), cam.width(), cam.height())) continue;
    for (Voxel& v : blk.voxels)
      if (v.weight > 0 && seenThrough(c, v.mean())) {
        if (v.misses < 0xffff) ++v.misses;
        if (v.miss_run < 0xff) ++v.miss_run;
        ++n;
      }
  }
  return n;
}

}  // namespace gf
