#include "estimator/mapping/dense_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "estimator/mapping/free_space.hpp"

namespace gf {
namespace {

VoxelMap::CarveRule carveRule(const MapOptions& o) {
  VoxelMap::CarveRule r;
  r.max_miss_ratio = o.max_miss_ratio;
  r.max_miss_run = o.max_miss_run;
  r.transient_span = static_cast<std::uint32_t>(std::lround(o.transient_span_s * 100));  // 10 ms stamps
  r.transient_misses = o.transient_misses;
  return r;
}

}  // namespace

DenseMap::DenseMap(const MapOptions& o, const CameraIntrinsics& cam)
    : opt_(o), cam_(cam), rays_(cam_, o.pixel_stride), map_(o.voxel_size_m, o.max_voxels) {
  validate(opt_);
  if (opt_.free_cell_m > 0) free_ = std::make_unique<FreeSpaceGrid>(opt_.free_cell_m);
}

void DenseMap::apply(const Submap& s, bool add) {
  // Same float arithmetic for add and remove: a point lands in the same voxel both times.
  const Eigen::Matrix3f R = s.T_w_c.R().cast<float>();
  const Eigen::Vector3f t = s.T_w_c.p.cast<float>();
  for (const CloudPoint& p : s.pts) {
    const Eigen::Vector3f p_w = R * p.p_c + t;
    if (!add) {
      map_.remove(p_w, p.rgb, p.weight);
      continue;
    }
    Voxel* v = map_.add(p_w, p.rgb, p.weight, s.stamp);
    if (!v || v->hits != 1 || !free_) continue;
    // New here: earlier keyframes that saw this space empty count as misses.
    const std::uint16_t seen_empty = free_->freeCount(p_w);
    if (seen_empty > v->misses) {
      v->misses = seen_empty;
      ++born_carved_;
    }
  }
}

std::uint32_t DenseMap::stampOf(TimeNs t_ns) {
  if (keyframes_ == 0) t0_ns_ = t_ns;
  const double ticks = std::floor(static_cast<double>(t_ns - t0_ns_) * 1e-7);  // 10 ms
  return static_cast<std::uint32_t>(std::clamp(ticks, 0.0, 4.0e9));
}

void DenseMap::fuseKeyframe(std::uint64_t id, const RgbdFrame& f, const Pose& T_w_c) {
  if (live_.count(id)) throw std::invalid_argument("DenseMap::fuseKeyframe: keyframe id fused twice");
  const std::vector<CloudPoint> pts = extractPoints(f, rays_, opt_, &last_filter_);
  const cv::Mat carve_depth = carvingDepth(f.depth, cam_, opt_);
  carved_ += carveFreeSpace(map_, carve_depth, cam_, T_w_c, opt_);
  Submap s{T_w_c, voxelAverage(pts, T_w_c, opt_.voxel_size_m), stampOf(f.t_ns)};
  apply(s, true);
  if (free_) free_->markFree(carve_depth, cam_, T_w_c, opt_);  // after: not against itself
  live_.emplace(id, std::move(s));
  ++keyframes_;
  if (opt_.prune_every > 0 && keyframes_ % static_cast<std::size_t>(opt_.prune_every) == 0)
    pruned_ += map_.prune(carveRule(opt_), 2);
}

bool DenseMap::updatePose(std::uint64_t id, const Pose& T_w_c) {
  auto it = live_.find(id);
  if (it == live_.end()) return false;
  Submap& s = it->second;
  const double dp = (T_w_c.p - s.T_w_c.p).norm();
  const double dq = s.T_w_c.q.angularDistance(T_w_c.q);
  if (dp <= opt_.repose_m && dq <= opt_.repose_rad) return false;
  apply(s, false);
  s.T_w_c = T_w_c;
  apply(s, true);
  ++moves_;
  return true;
}

void DenseMap::freeze(std::uint64_t id) { live_.erase(id); }

std::vector<std::uint64_t> DenseMap::liveIds() const {
  std::vector<std::uint64_t> ids;
  for (const auto& kv : live_) ids.push_back(kv.first);
  return ids;
}

std::vector<MapPoint> DenseMap::points() const {
  return map_.points(opt_.min_observations, carveRule(opt_));
}

DenseMap::Stats DenseMap::stats() const {
  Stats s;
  s.keyframes = keyframes_;
  s.live_submaps = live_.size();
  for (const auto& kv : live_) s.submap_points += kv.second.pts.size();
  s.voxels = map_.size();
  s.blocks = map_.blocks().size();
  s.refused = map_.dropped();
  s.moves = moves_;
  s.carved = carved_;
  s.pruned = pruned_;
  s.born_carved = born_carved_;
  s.free_cells = free_ ? free_->cells() : 0;
  s.memory_bytes = map_.memoryBytes() + (free_ ? free_->memoryBytes() : 0);
  for (const auto& kv : live_) s.memory_bytes += kv.second.pts.capacity() * sizeof(CloudPoint);
  return s;
}

}  // namespace gf
