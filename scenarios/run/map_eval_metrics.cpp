// Map accuracy, completeness and ghosts against reference surface samples (map_eval.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

#include <opencv2/imgproc.hpp>

#include "scenarios/run/map_eval.hpp"
#include "scenarios/run/metrics.hpp"

namespace gf {
namespace {

std::uint64_t cellKey(std::int64_t x, std::int64_t y, std::int64_t z) {
  constexpr std::int64_t kOff = 1 << 20, kMask = (1 << 21) - 1;
  return (static_cast<std::uint64_t>((x + kOff) & kMask) << 42) |
         (static_cast<std::uint64_t>((y + kOff) & kMask) << 21) | static_cast<std::uint64_t>((z + kOff) & kMask);
}

/// Points bucketed on a cubic grid.
class Grid {
 public:
  Grid(double cell, const std::vector<Eigen::Vector3d>& pts) : cell_(cell), pts_(pts) {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector3i c = cellOf(pts[i]);
      cells_[cellKey(c.x(), c.y(), c.z())].push_back(static_cast<std::uint32_t>(i));
    }
  }
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const {
    return (p / cell_).array().floor().cast<int>();
  }
  /// Calls f(index) for every point in the cells within `ring` cells of p's cell.
  template <class F>
  void around(const Eigen::Vector3d& p, int ring, F&& f) const {
    const Eigen::Vector3i c = cellOf(p);
    for (int dz = -ring; dz <= ring; ++dz)
      for (int dy = -ring; dy <= ring; ++dy)
        for (int dx = -ring; dx <= ring; ++dx) {
          const auto it = cells_.find(cellKey(c.x() + dx, c.y() + dy, c.z() + dz));
          if (it == cells_.end()) continue;
          for (std::uint32_t i : it->second) f(i);
        }
  }
  const Eigen::Vector3d& operator[](std::size_t i) const { return pts_[i]; }

 private:
  double cell_;
  const std::vector<Eigen::Vector3d>& pts_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

// Distance of p to the surface sampled by ref[i]: point-to-plane where a normal is known,
// never below point-to-point minus the sample spacing (the plane only holds near the sample).
double surfaceError(const Eigen::Vector3d& p, const SurfacePoint& r, double spacing) {
  const double pp = (p - r.p).norm();
  if (!r.has_normal) return pp;
  return std::max(std::fabs(r.n.dot(p - r.p)), pp - spacing);
}

double nearestSurface(const Eigen::Vector3d& p, const Grid& grid, const std::vector<SurfacePoint>& ref,
                      const MapEvalOptions& o) {
  double best = o.search_radius_m;
  const auto visit = [&](std::uint32_t i) { best = std::min(best, surfaceError(p, ref[i], o.reference_spacing_m)); };
  grid.around(p, 1, visit);
  if (best > o.completeness_radius_m) {
    const int ring = static_cast<int>(std::ceil(o.search_radius_m / o.completeness_radius_m));
    grid.around(p, ring, visit);
  }
  return best;
}

bool nearPerson(const Eigen::Vector3d& p, const std::vector<Eigen::Vector2d>& people, double reach) {
  for (const auto& q : people)
    if ((p.head<2>() - q).squaredNorm() < reach * reach) return true;
  return false;
}

}  // namespace

std::vector<SurfacePoint> dedupReference(const std::vector<SurfacePoint>& ref, double cell_m) {
  std::unordered_map<std::uint64_t, bool> seen;
  std::vector<SurfacePoint> out;
  for (const auto& r : ref) {
    const Eigen::Vector3i c = (r.p / cell_m).array().floor().cast<int>();
    if (seen.emplace(cellKey(c.x(), c.y(), c.z()), true).second) out.push_back(r);
  }
  return out;
}

std::vector<SurfacePoint> pointsAsReference(const std::vector<Eigen::Vector3d>& pts) {
  std::vector<SurfacePoint> out(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) out[i].p = pts[i];
  return out;
}

RgbdFrame maskedFrame(const RgbdFrame& f, const cv::Mat& mask, int dilate_px) {
  if (mask.size() != f.depth.size()) throw std::invalid_argument("maskedFrame: mask size differs from the image");
  cv::Mat m = mask != 0, grown;
  if (dilate_px > 0)
    cv::dilate(m, grown, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * dilate_px + 1, 2 * dilate_px + 1)));
  else grown = m;
  RgbdFrame out;
  out.t_ns = f.t_ns;
  out.rgb = f.rgb.clone();
  out.depth = f.depth.clone();
  out.depth.setTo(cv::Scalar(1), grown);  // 1 mm: "unknown", below every depth range
  return out;
}

MapAccuracy evaluateMap(const std::vector<Eigen::Vector3d>& map, const std::vector<SurfacePoint>& ref,
                        const std::vector<Eigen::Vector2d>& people, const MapEvalOptions& o) {
  MapAccuracy a;
  a.points = map.size();
  a.reference = ref.size();
  if (map.empty() || ref.empty()) return a;
  std::vector<Eigen::Vector3d> ref_p;
  ref_p.reserve(ref.size());
  for (const auto& r : ref) ref_p.push_back(r.p);
  const Grid ref_grid(o.completeness_radius_m, ref_p);
  std::vector<double> err;
  err.reserve(map.size());
  std::size_t outliers = 0;
  for (const auto& p : map) {
    err.push_back(nearestSurface(p, ref_grid, ref, o));
    if (err.back() <= o.outlier_m) continue;
    ++outliers;
    if (p.z() > o.floor_z_m && nearPerson(p, people, o.person_reach_m)) ++a.ghosts;
  }
  double sum = 0;
  for (double e : err) sum += e;
  a.mean_m = sum / err.size();
  a.median_m = percentile(err, 50);
  a.p90_m = percentile(err, 90);
  a.outlier_share = double(outliers) / map.size();
  a.ghost_share = double(a.ghosts) / map.size();
  const Grid map_grid(o.completeness_radius_m, map);
  std::size_t covered = 0;
  const double r2 = o.completeness_radius_m * o.completeness_radius_m;
  for (const auto& r : ref_p) {
    bool hit = false;
    map_grid.around(r, 1, [&](std::uint32_t i) { hit = hit || (map_grid[i] - r).squaredNorm() <= r2; });
    covered += hit ? 1 : 0;
  }
  a.completeness = double(covered) / ref_p.size();
  return a;
}

nlohmann::json MapAccuracy::toJson() const {
  return {{"points", points}, {"reference_points", reference}, {"accuracy_mean_m", mean_m},
          {"accuracy_median_m", median_m}, {"accuracy_p90_m", p90_m}, {"completeness", completeness},
          {"outlier_share", outlier_share}, {"ghost_points", ghosts}, {"ghost_share", ghost_share}};
}

}  // namespace gf
