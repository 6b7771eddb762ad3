#include "estimator/mapping/voxel_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gf {
namespace {

// Floor division for block coordinates (voxel indices may be negative).
int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

std::uint8_t toByte(float v) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

}  // namespace

VoxelMap::VoxelMap(double voxel_size_m, std::size_t max_voxels)
    : voxel_(voxel_size_m), inv_voxel_(static_cast<float>(1.0 / voxel_size_m)), max_voxels_(max_voxels) {
  if (!(voxel_size_m > 0)) throw std::invalid_argument("VoxelMap: voxel size must be > 0");
}

Eigen::Vector3i VoxelMap::voxelOf(const Eigen::Vector3f& p) const {
  return Eigen::Vector3i(static_cast<int>(std::floor(p.x() * inv_voxel_)),
                         static_cast<int>(std::floor(p.y() * inv_voxel_)),
                         static_cast<int>(std::floor(p.z() * inv_voxel_)));
}

// 21 bits per axis (blocks of 8 voxels: +-2^20 blocks = +-25 km at 3 cm voxels).
std::uint64_t VoxelMap::blockKey(const Eigen::Vector3i& b) {
  constexpr std::int64_t kOff = 1 << 20, kMask = (1 << 21) - 1;
  return (static_cast<std::uint64_t>((b.x() + kOff) & kMask) << 42) |
         (static_cast<std::uint64_t>((b.y() + kOff) & kMask) << 21) |
         static_cast<std::uint64_t>((b.z() + kOff) & kMask);
}

Voxel* VoxelMap::lookup(const Eigen::Vector3f& p_w, bool create) {
  const Eigen::Vector3i v = voxelOf(p_w);
  const Eigen::Vector3i b(floorDiv(v.x(), kBlock), floorDiv(v.y(), kBlock), floorDiv(v.z(), kBlock));
  const Eigen::Vector3i l = v - kBlock * b;
  const int local = l.x() + kBlock * (l.y() + kBlock * l.z());
  const std::uint64_t key = blockKey(b);
  auto it = blocks_.find(key);
  if (it == blocks_.end()) {
    if (!create || n_voxels_ >= max_voxels_) return nullptr;
    it = blocks_.emplace(key, Block()).first;
    it->second.centre = (b.cast<float>() * kBlock + Eigen::Vector3f::Constant(0.5f * kBlock)) *
                        static_cast<float>(voxel_);
  }
  Block& blk = it->second;
  if (blk.index[local] >= 0) return &blk.voxels[blk.index[local]];
  if (!create || n_voxels_ >= max_voxels_) return nullptr;
  blk.index[local] = static_cast<std::int16_t>(blk.voxels.size());
  blk.voxels.emplace_back();
  blk.voxels.back().local = static_cast<std::uint16_t>(local);
  ++n_voxels_;
  return &blk.voxels.back();
}

Voxel* VoxelMap::add(const Eigen::Vector3f& p_w, const Eigen::Vector3f& rgb, float weight, std::uint32_t stamp) {
  Voxel* v = lookup(p_w, true);
  if (!v) {
    ++dropped_;
    return nullptr;
  }
  v->first_hit = v->hits == 0 ? stamp : std::min(v->first_hit, stamp);
  v->last_hit = v->hits == 0 ? stamp : std::max(v->last_hit, stamp);
  v->sum += weight * p_w;
  v->rgb += weight * rgb;
  v->weight += weight;
  if (v->hits < 0xffff) ++v->hits;
  v->miss_run = 0;
  return v;
}

void VoxelMap::remove(const Eigen::Vector3f& p_w, const Eigen::Vector3f& rgb, float weight) {
  Voxel* v = lookup(p_w, false);
  if (!v) return;
  v->sum -= weight * p_w;
  v->rgb -= weight * rgb;
  v->weight -= weight;
  if (v->hits > 0) --v->hits;
  if (v->weight > 0.5f && v->hits > 0) return;
  const Eigen::Vector3i vi = voxelOf(p_w);
  const Eigen::Vector3i b(floorDiv(vi.x(), kBlock), floorDiv(vi.y(), kBlock), floorDiv(vi.z(), kBlock));
  const std::uint64_t key = blockKey(b);
  Block& blk = blocks_.at(key);
  erase(key, blk, blk.index[v->local]);
}

void VoxelMap::erase(std::uint64_t key, Block& blk, int i) {
  blk.index[blk.voxels[i].local] = -1;
  if (i + 1 != static_cast<int>(blk.voxels.size())) {
    blk.voxels[i] = blk.voxels.back();
    blk.index[blk.voxels[i].local] = static_cast<std::int16_t>(i);
  }
  blk.voxels.pop_back();
  --n_voxels_;
  if (blk.voxels.empty()) blocks_.erase(key);
}

const Voxel* VoxelMap::find(const Eigen::Vector3f& p_w) const {
  return const_cast<VoxelMap*>(this)->lookup(p_w, false);
}

std::vector<MapPoint> VoxelMap::points(int min_hits, const CarveRule& r) const {
  std::vector<MapPoint> out;
  out.reserve(n_voxels_);
  for (const auto& [key, blk] : blocks_)
    for (const Voxel& v : blk.voxels) {
      if (v.hits < min_hits || carved(v, r) || v.weight <= 0) continue;
      MapPoint p;
      p.p = v.mean();
      const Eigen::Vector3f c = v.rgb / v.weight;
      p.rgb = {toByte(c.x()), toByte(c.y()), toByte(c.z())};
      out.push_back(p);
    }
  return out;
}

std::size_t VoxelMap::prune(const CarveRule& r, int slack) {
  std::size_t n = 0;
  for (auto it = blocks_.begin(); it != blocks_.end();) {
    Block& blk = it->second;
    for (int i = static_cast<int>(blk.voxels.size()) - 1; i >= 0; --i) {
      const Voxel& v = blk.voxels[i];
      if (!carved(v, r, slack)) continue;
      blk.index[v.local] = -1;
      if (i + 1 != static_cast<int>(blk.voxels.size())) {
        blk.voxels[i] = blk.voxels.back();
        blk.index[blk.voxels[i].local] = static_cast<std::int16_t>(i);
      }
      blk.voxels.pop_back();
      --n_voxels_;
      ++n;
    }
    it = blk.voxels.empty() ? blocks_.erase(it) : std::next(it);
  }
  return n;
}

std::size_t VoxelMap::memoryBytes() const {
  std::size_t bytes = blocks_.bucket_count() * sizeof(void*);
  for (const auto& [key, blk] : blocks_)
    bytes += sizeof(Block) + sizeof(key) + 2 * sizeof(void*) + blk.voxels.capacity() * sizeof(Voxel);
  return bytes;
}

}  // namespace gf
