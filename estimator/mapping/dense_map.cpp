#include "estimator/mapping/dense_map.hpp"

#include <cmath>
#include <stdexcept>

#include "estimator/mapping/free_space.hpp"

namespace gf {

DenseMap::DenseMap(const MapOptions& o, const CameraIntrinsics& cam)
    : opt_(o), cam_(cam), rays_(cam_, o.pixel_stride), map_(o.voxel_size_m, o.max_voxels) {
  validate(opt_);
}

void DenseMap::apply(const Submap& s, bool add) {
  // Same float arithmetic for add and remove: a point lands in the same voxel both times.
  const Eigen::Matrix3f R = s.T_w_c.R().cast<float>();
  const Eigen::Vector3f t = s.T_w_c.p.cast<float>();
  for (const CloudPoint& p : s.pts) {
    const Eigen::Vector3f p_w = R * p.p_c + t;
    if (add) map_.add(p_w, p.rgb, p.weight);
    else map_.remove(p_w, p.rgb, p.weight);
  }
}

void DenseMap::fuseKeyframe(std::uint64_t id, const RgbdFrame& f, const Pose& T_w_c) {
  if (live_.count(id)) throw std::invalid_argument("DenseMap::fuseKeyframe: keyframe id fused twice");
  const std::vector<CloudPoint> pts = extractPoints(f, rays_, opt_, &last_filter_);
  carved_ += carveFreeSpace(map_, f.depth, cam_, T_w_c, opt_);
  Submap s{T_w_c, voxelAverage(pts, T_w_c, opt_.voxel_size_m)};
  apply(s, true);
  live_.emplace(id, std::move(s));
  ++keyframes_;
  if (opt_.prune_every > 0 && keyframes_ % static_cast<std::size_t>(opt_.prune_every) == 0)
    pruned_ += map_.prune(opt_.max_miss_ratio, opt_.max_miss_run, 2);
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
  return map_.points(opt_.min_observations, opt_.max_miss_ratio, opt_.max_miss_run);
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
  s.memory_bytes = map_.memoryBytes();
  for (const auto& kv : live_) s.memory_bytes += kv.second.pts.capacity() * sizeof(CloudPoint);
  return s;
}

}  // namespace gf
