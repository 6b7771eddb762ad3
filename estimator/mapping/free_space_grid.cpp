#include "estimator/mapping/free_space_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gf {
namespace {

constexpr int kLevels = 6;  // footprints up to carve_stride * 32 px

// 2x2 minimum then 3x3 erosion; 0 (unknown) wins over any depth.
cv::Mat nextLevel(const cv::Mat& a) {
  const int rows = (a.rows + 1) / 2, cols = (a.cols + 1) / 2;
  cv::Mat pooled(rows, cols, CV_32FC1);
  const auto minKnown = [](float x, float y) { return (x <= 0 || y <= 0) ? 0.f : std::min(x, y); };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      float m = 1e9f;
      for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di)
          m = minKnown(m, a.at<float>(std::min(2 * j + dj, a.rows - 1), std::min(2 * i + di, a.cols - 1)));
      pooled.at<float>(j, i) = m;
    }
  cv::Mat out(rows, cols, CV_32FC1);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      float m = 1e9f;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
          m = minKnown(m, pooled.at<float>(std::clamp(j + dj, 0, rows - 1), std::clamp(i + di, 0, cols - 1)));
      out.at<float>(j, i) = m;
    }
  return out;
}

}  // namespace

std::vector<cv::Mat> minPyramid(const cv::Mat& carve_depth, int levels) {
  std::vector<cv::Mat> pyr{carve_depth};
  for (int k = 1; k < levels && pyr.back().rows > 1 && pyr.back().cols > 1; ++k)
    pyr.push_back(nextLevel(pyr.back()));
  return pyr;
}

FreeSpaceGrid::FreeSpaceGrid(double cell_m) : cell_(cell_m) {
  if (!(cell_m > 0)) throw std::invalid_argument("FreeSpaceGrid: cell size must be > 0");
}

std::uint64_t FreeSpaceGrid::keyOf(const Eigen::Vector3i& c) const {
  constexpr std::int64_t kOff = 1 << 20, kMask = (1 << 21) - 1;
  return (static_cast<std::uint64_t>((c.x() + kOff) & kMask) << 42) |
         (static_cast<std::uint64_t>((c.y() + kOff) & kMask) << 21) |
         static_cast<std::uint64_t>((c.z() + kOff) & kMask);
}

std::uint16_t FreeSpaceGrid::freeCount(const Eigen::Vector3f& p_w) const {
  const Eigen::Vector3i c = (p_w.cast<double>() / cell_).array().floor().cast<int>();
  const auto it = cells_.find(keyOf(c));
  return it == cells_.end() ? 0 : it->second;
}

std::size_t FreeSpaceGrid::markFree(const cv::Mat& carve_depth, const CameraModel& cam, const Pose& T_w_c,
                                    const MapOptions& o) {
  const std::vector<cv::Mat> pyr = minPyramid(carve_depth, kLevels);
  const double zmax = o.depth_max_m, r = 0.5 * std::sqrt(3.0) * cell_;
  // World bounding box of the frustum (camera centre and the image corners at zmax).
  Eigen::Vector3d lo = T_w_c.p, hi = T_w_c.p;
  for (const auto& [u, v] : {std::pair<double, double>{0, 0}, {cam.width(), 0.0}, {0.0, cam.height()},
                             {cam.width(), cam.height()}}) {
    const Eigen::Vector3d ray((u - cam.cx()) / cam.fx(), (v - cam.cy()) / cam.fy(), 1.0);
    const Eigen::Vector3d p = T_w_c * (zmax * ray);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3i c0 = (lo / cell_).array().floor().cast<int>(), c1 = (hi / cell_).array().floor().cast<int>();
  const Pose T_c_w = T_w_c.inverse();
  const Eigen::Matrix3d R = T_c_w.R();
  const double f = std::max(cam.fx(), cam.fy()), s0 = o.carve_stride;
  std::size_t marked = 0;
  for (int z = c0.z(); z <= c1.z(); ++z)
    for (int y = c0.y(); y <= c1.y(); ++y)
      for (int x = c0.x(); x <= c1.x(); ++x) {
        const Eigen::Vector3d p = R * ((Eigen::Vector3d(x, y, z) + Eigen::Vector3d::Constant(0.5)) * cell_) + T_c_w.p;
        if (p.z() - r < o.depth_min_m || p.z() > zmax) continue;
        const double u = cam.fx() * p.x() / p.z() + cam.cx(), v = cam.fy() * p.y() / p.z() + cam.cy();
        if (u < 0 || v < 0 || u >= cam.width() || v >= cam.height()) continue;
        const double r_px = f * r / (p.z() - r);
        int k = 0;
        while (k < static_cast<int>(pyr.size()) && s0 * (1 << k) < r_px) ++k;
        if (k == static_cast<int>(pyr.size())) continue;  // footprint too large: unknown
        const double sk = s0 * (1 << k);
        const cv::Mat& L = pyr[k];
        const int i = std::min(static_cast<int>(u / sk), L.cols - 1), j = std::min(static_cast<int>(v / sk), L.rows - 1);
        const float d = L.at<float>(j, i);
        if (d <= 0 || d <= (p.z() + r) * (1 + o.carve_depth_ratio) + o.carve_margin_m) continue;
        std::uint16_t& n = cells_[keyOf({x, y, z})];
        if (n < 0xffff) ++n;
        ++marked;
      }
  return marked;
}

std::size_t FreeSpaceGrid::memoryBytes() const {
  return cells_.bucket_count() * sizeof(void*) + cells_.size() * (sizeof(std::uint64_t) + 2 * sizeof(void*) + 8);
}

}  // namespace gf
