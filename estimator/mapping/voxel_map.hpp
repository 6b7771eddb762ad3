// Voxel-hashed colour point map: the world is cut into cubic voxels of edge `voxel_size_m`;
// each occupied voxel holds the running sums of the points that fell into it (position and
// colour) and how many keyframes hit it or saw through it. Voxels live in blocks of 8x8x8
// kept in a hash map keyed by block coordinates, so memory grows with the observed surface
// only (no dense 3-D array); inside a block a 512-entry index table gives O(1) access, and the
// block list lets free-space carving cull whole blocks against the camera frustum.
// Sums (not means) make fusion reversible: remove() undoes add() exactly in the same voxel,
// which is how a keyframe's points move when the sliding window re-optimizes its pose.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

namespace gf {

/// One exported map point: world position (m) and colour (R, G, B).
struct MapPoint {
  Eigen::Vector3f p = Eigen::Vector3f::Zero();  // m, map (world) frame
  std::array<std::uint8_t, 3> rgb{{0, 0, 0}};   // R, G, B
};

struct Voxel {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();  // sum of fused positions, m (world)
  Eigen::Vector3f rgb = Eigen::Vector3f::Zero();  // sum of fused colours (R, G, B in 0..255)
  float weight = 0;          // number of pixels fused (sums / weight = means)
  std::uint16_t hits = 0;    // keyframe entries that landed here
  std::uint16_t misses = 0;  // keyframes whose depth showed free space behind it
  std::uint16_t local = 0;   // index inside its block (x + 8 y + 64 z)
  std::uint8_t miss_run = 0; // misses since the last hit (what moved away stays seen through)
  std::uint32_t first_hit = 0, last_hit = 0;  // stamps (add()) of the earliest / latest hit

  Eigen::Vector3f mean() const { return sum / weight; }
};

class VoxelMap {
 public:
  static constexpr int kBlock = 8;  // voxels per block edge

  struct Block {
    std::array<std::int16_t, kBlock * kBlock * kBlock> index;  // local -> voxels[i], -1 empty
    std::vector<Voxel> voxels;
    Eigen::Vector3f centre = Eigen::Vector3f::Zero();  // m, world
    Block() { index.fill(-1); }
  };

  VoxelMap(double voxel_size_m, std::size_t max_voxels);

  /// Fuses `weight` pixels with mean position p_w (m, world) and mean colour; counts one hit
  /// at `stamp` (the keyframe's time, DenseMap: 10 ms units since its first keyframe).
  /// Returns the voxel, or nullptr (nothing fused) when a new voxel would exceed max_voxels.
  Voxel* add(const Eigen::Vector3f& p_w, const Eigen::Vector3f& rgb, float weight, std::uint32_t stamp = 0);
  /// Undoes add() with the same arguments; deletes the voxel when nothing is left in it.
  /// A voxel deleted meanwhile (pruned) is ignored.
  void remove(const Eigen::Vector3f& p_w, const Eigen::Vector3f& rgb, float weight);
  /// The voxel holding p_w, or nullptr.
  const Voxel* find(const Eigen::Vector3f& p_w) const;

  /// When a voxel counts as carved away (empty space, or something that moved).
  struct CarveRule {
    double max_miss_ratio = 1.0;       // misses > ratio * hits
    int max_miss_run = 3;              // or this many misses in a row since the last hit
    std::uint32_t transient_span = 0;  // or all hits within this stamp span (0 = off) ...
    int transient_misses = 1;          // ... and at least this many misses
  };
  /// Carved under `r`, each miss threshold raised by `slack` (prune: delete only clear cases).
  static bool carved(const Voxel& v, const CarveRule& r, int slack = 0) {
    if (v.misses > r.max_miss_ratio * v.hits + slack || v.miss_run >= r.max_miss_run + slack) return true;
    return r.transient_span > 0 && v.last_hit - v.first_hit < r.transient_span &&
           v.misses >= r.transient_misses + slack;
  }
  /// Points of the voxels seen by >= min_hits keyframes and not carved away.
  std::vector<MapPoint> points(int min_hits, const CarveRule& r) const;
  /// Deletes the voxels carved(v, r, slack); returns how many.
  std::size_t prune(const CarveRule& r, int slack);

  std::unordered_map<std::uint64_t, Block>& blocks() { return blocks_; }
  const std::unordered_map<std::uint64_t, Block>& blocks() const { return blocks_; }
  std::size_t size() const { return n_voxels_; }
  std::size_t dropped() const { return dropped_; }  // points refused at the voxel cap
  double voxelSize() const { return voxel_; }
  /// Approximate heap bytes (blocks, voxels, hash buckets).
  std::size_t memoryBytes() const;

 private:
  Eigen::Vector3i voxelOf(const Eigen::Vector3f& p_w) const;
  static std::uint64_t blockKey(const Eigen::Vector3i& b);
  Voxel* lookup(const Eigen::Vector3f& p_w, bool create);
  void erase(std::uint64_t key, Block& blk, int i);

  double voxel_;
  float inv_voxel_;
  std::size_t max_voxels_;
  std::size_t n_voxels_ = 0, dropped_ = 0;
  std::unordered_map<std::uint64_t, Block> blocks_;
};

}  // namespace gf
