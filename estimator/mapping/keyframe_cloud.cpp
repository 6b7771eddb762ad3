#include "estimator/mapping/keyframe_cloud.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

#include <opencv2/core.hpp>

namespace gf {
namespace {

// Depth-edge test: any 4-neighbour (at the stride) with a valid depth differing by more than
// `jump` * z from this pixel's depth z marks a discontinuity (mixed pixels, silhouettes).
bool onEdge(const cv::Mat& depth, int u, int v, int s, float z_mm, float jump) {
  const int du[4] = {-s, s, 0, 0}, dv[4] = {0, 0, -s, s};
  for (int k = 0; k < 4; ++k) {
    const int uu = u + du[k], vv = v + dv[k];
    if (uu < 0 || vv < 0 || uu >= depth.cols || vv >= depth.rows) continue;
    const float zn = depth.at<std::uint16_t>(vv, uu);
    if (zn > 0 && std::fabs(zn - z_mm) > jump * z_mm) return true;
  }
  return false;
}

std::uint64_t packKey(const Eigen::Vector3f& p, float inv) {
  const auto q = [inv](float x) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(x * inv)) + (1 << 20)) & 0x1fffff;
  };
  return (q(p.x()) << 42) | (q(p.y()) << 21) | q(p.z());
}

}  // namespace

RayTable::RayTable(const CameraModel& cam, int stride) : stride_(stride) {
  if (stride < 1) throw std::invalid_argument("RayTable: stride must be >= 1");
  cols_ = (cam.width() + stride - 1) / stride;
  rows_ = (cam.height() + stride - 1) / stride;
  rays_.resize(static_cast<std::size_t>(cols_) * rows_);
  for (int j = 0; j < rows_; ++j)
    for (int i = 0; i < cols_; ++i)
      rays_[j * cols_ + i] = cam.unproject(Eigen::Vector2d(i * stride, j * stride)).cast<float>();
}

std::vector<CloudPoint> extractPoints(const RgbdFrame& f, const RayTable& rays, const MapOptions& o,
                                      DepthFilterStats* stats) {
  if (f.depth.type() != CV_16UC1 || f.rgb.type() != CV_8UC3 || f.depth.size() != f.rgb.size())
    throw std::invalid_argument("extractPoints: expected registered CV_8UC3 rgb and CV_16UC1 depth");
  const int s = rays.stride();
  if ((f.depth.cols + s - 1) / s != rays.cols() || (f.depth.rows + s - 1) / s != rays.rows())
    throw std::invalid_argument("extractPoints: image size differs from the camera calibration");
  DepthFilterStats st;
  std::vector<CloudPoint> out;
  out.reserve(static_cast<std::size_t>(rays.cols()) * rays.rows());
  const float zmin = static_cast<float>(o.depth_min_m * 1e3), zmax = static_cast<float>(o.depth_max_m * 1e3);
  const float jump = static_cast<float>(o.edge_max_jump);
  for (int j = 0; j < rays.rows(); ++j) {
    const int v = j * s;
    const std::uint16_t* drow = f.depth.ptr<std::uint16_t>(v);
    const cv::Vec3b* crow = f.rgb.ptr<cv::Vec3b>(v);
    for (int i = 0; i < rays.cols(); ++i) {
      const int u = i * s;
      ++st.sampled;
      const float z_mm = drow[u];
      if (z_mm <= 0) { ++st.no_depth; continue; }
      if (z_mm < zmin || z_mm > zmax) { ++st.out_of_range; continue; }
      if (jump > 0 && onEdge(f.depth, u, v, s, z_mm, jump)) { ++st.edges; continue; }
      CloudPoint p;
      p.p_c = rays.ray(i, j) * (z_mm * 1e-3f);
      p.rgb = Eigen::Vector3f(crow[u][2], crow[u][1], crow[u][0]);  // BGR -> RGB
      p.weight = 1;
      out.push_back(p);
    }
  }
  st.kept = out.size();
  if (stats) *stats = st;
  return out;
}

std::vector<CloudPoint> voxelAverage(const std::vector<CloudPoint>& pts, const Pose& T_w_c, double voxel_m) {
  const Eigen::Matrix3f R = T_w_c.R().cast<float>();
  const Eigen::Vector3f t = T_w_c.p.cast<float>();
  const float inv = static_cast<float>(1.0 / voxel_m);
  std::unordered_map<std::uint64_t, std::uint32_t> slot;
  slot.reserve(pts.size() / 2 + 16);
  std::vector<CloudPoint> out;
  out.reserve(pts.size() / 2 + 16);
  for (const CloudPoint& p : pts) {
    const auto [it, fresh] = slot.emplace(packKey(R * p.p_c + t, inv), static_cast<std::uint32_t>(out.size()));
    if (fresh) out.emplace_back();
    CloudPoint& q = out[it->second];  // running sums first, means below
    q.p_c += p.weight * p.p_c;
    q.rgb += p.weight * p.rgb;
    q.weight += p.weight;
  }
  for (CloudPoint& q : out) {
    q.p_c /= q.weight;
    q.rgb /= q.weight;
  }
  return out;
}

}  // namespace gf
