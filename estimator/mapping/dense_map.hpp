// The dense colour map: keyframes fused into a voxel-hashed colour point cloud.
//
// Why a colour point cloud on a voxel grid (one averaged point per voxel) and not a TSDF or
// surfels: the consumer is navigation and inspection (a PLY and an occupancy slice), the
// depth is a 15 Hz RGB-D camera whose noise grows with z^2, and the poses move while their
// keyframes are in the sliding window. Sums per voxel make a keyframe's contribution exactly
// removable (re-fusion after re-optimization costs one pass over its few ten-thousand points),
// a point per voxel keeps memory at ~40 B per occupied surface voxel, and free-space carving
// (free_space.hpp) plus a minimum number of observing keyframes remove walking people and
// flying pixels. A TSDF would need dense blocks around the surface (~10x the memory at the same
// resolution) and de-integration of a whole frustum per moved keyframe; surfels need normals
// and radius handling for little gain at 3 cm.
//
// Each keyframe keeps a sub-map (its points averaged per voxel, in its camera frame) while its
// pose may still change: updatePose() removes and re-adds it at the new pose; freeze() drops
// the sub-map once the pose is final (the points stay in the map). Deterministic, one thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "estimator/frontend/camera_model.hpp"
#include "estimator/mapping/free_space_grid.hpp"
#include "estimator/mapping/keyframe_cloud.hpp"
#include "estimator/mapping/map_options.hpp"
#include "estimator/mapping/voxel_map.hpp"
#include "estimator/types/calibration.hpp"
#include "estimator/types/measurements.hpp"
#include "estimator/types/pose.hpp"

namespace gf {

class DenseMap {
 public:
  struct Stats {
    std::size_t keyframes = 0;      // fused so far
    std::size_t live_submaps = 0;   // keyframes whose pose may still move
    std::size_t submap_points = 0;  // points held by the live sub-maps
    std::size_t voxels = 0, blocks = 0;
    std::size_t refused = 0;        // points refused at the max_voxels cap
    std::size_t moves = 0;          // re-fusions after a pose update
    std::size_t carved = 0;         // voxel misses counted by free-space carving
    std::size_t pruned = 0;         // voxels deleted as carved away
    std::size_t free_cells = 0;     // free-space memory cells seen empty
    std::size_t born_carved = 0;    // new voxels that started with misses (space seen empty)
    std::size_t memory_bytes = 0;   // voxel map + live sub-maps (approximate)
  };

  /// Throws std::invalid_argument on invalid options or intrinsics.
  DenseMap(const MapOptions& o, const CameraIntrinsics& cam);

  /// Fuses one keyframe (registered RGB + depth) seen from camera pose T_w_c (optical frame
  /// in the map frame); carves free space with its depth first. `id` must be new.
  void fuseKeyframe(std::uint64_t id, const RgbdFrame& f, const Pose& T_w_c);
  /// New pose for a live keyframe: its points move when it moved more than repose_m /
  /// repose_rad. Returns true when re-fused; false for unknown or frozen ids.
  bool updatePose(std::uint64_t id, const Pose& T_w_c);
  /// The keyframe's pose is final: drop its sub-map (its points stay).
  void freeze(std::uint64_t id);
  bool isLive(std::uint64_t id) const { return live_.count(id) > 0; }
  std::vector<std::uint64_t> liveIds() const;

  /// Exported points: voxels seen by >= min_observations keyframes and not carved away.
  std::vector<MapPoint> points() const;
  Stats stats() const;
  const VoxelMap& voxels() const { return map_; }
  const MapOptions& options() const { return opt_; }
  /// Filter counts of the last fused keyframe.
  const DepthFilterStats& lastFilterStats() const { return last_filter_; }

 private:
  struct Submap {
    Pose T_w_c;
    std::vector<CloudPoint> pts;  // camera frame
    std::uint32_t stamp = 0;      // keyframe time, 10 ms units since the first keyframe
  };
  std::uint32_t stampOf(TimeNs t_ns);
  void apply(const Submap& s, bool add);

  MapOptions opt_;
  CameraModel cam_;
  RayTable rays_;
  VoxelMap map_;
  std::unique_ptr<FreeSpaceGrid> free_;  // null when free_cell_m == 0
  std::map<std::uint64_t, Submap> live_;
  DepthFilterStats last_filter_;
  std::size_t keyframes_ = 0, moves_ = 0, carved_ = 0, pruned_ = 0, born_carved_ = 0;
  TimeNs t0_ns_ = 0;  // time of the first fused keyframe (stamps count from it)
};

}  // namespace gf
