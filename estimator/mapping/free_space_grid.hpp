// Free-space memory: which coarse cells of the world keyframes have seen as empty. Carving
// (free_space.hpp) only counts misses on voxels that already exist; a person who walks into
// space the camera saw empty a moment (or a minute) earlier, and is then never looked at again
// (the robot drove past), would stay in the map. A voxel created in a cell that earlier
// keyframes saw empty starts with those views as misses (DenseMap), so the usual rule
// (misses > max_miss_ratio * hits) removes it unless later keyframes confirm it many times.
//
// A cell (edge free_cell_m, bounding sphere radius r) counts as seen empty by a keyframe only
// when every measured depth over its whole image footprint lies behind it: the depth used is
// the minimum over a window of at least the footprint radius (a min-pyramid of the carving
// depth, no depth = unknown), compared with z + r + carve_margin_m + carve_depth_ratio * z.
// Static surfaces therefore never lie in a cell marked empty (within the carving tolerance).
// Memory: one 16-bit count per cell seen empty, in a hash map (~30 B per cell).
#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "estimator/frontend/camera_model.hpp"
#include "estimator/mapping/map_options.hpp"
#include "estimator/types/pose.hpp"

namespace gf {

class FreeSpaceGrid {
 public:
  /// cell_m > 0: cell edge, m. Throws std::invalid_argument otherwise.
  explicit FreeSpaceGrid(double cell_m);

  /// Counts one "seen empty" on every cell of the keyframe's frustum (optical depth up to
  /// o.depth_max_m) that lies in front of the measured depth over its whole footprint.
  /// carve_depth: carvingDepth() of the keyframe (CV_32FC1, m, 0 unknown) on cells of
  /// o.carve_stride px. Returns the cells marked.
  std::size_t markFree(const cv::Mat& carve_depth, const CameraModel& cam, const Pose& T_w_c,
                       const MapOptions& o);
  /// Keyframes that saw the cell holding p_w (m, world) empty.
  std::uint16_t freeCount(const Eigen::Vector3f& p_w) const;
  std::size_t cells() const { return cells_.size(); }
  /// Approximate heap bytes.
  std::size_t memoryBytes() const;

 private:
  std::uint64_t keyOf(const Eigen::Vector3i& c) const;

  double cell_;
  std::unordered_map<std::uint64_t, std::uint16_t> cells_;
};

/// Min-pyramid of a carving depth image: level 0 is the image, level k+1 the 2x2 minimum of
/// level k eroded over 3x3 (0 = unknown wins). A pixel's value at level k is a lower bound of
/// the depth within at least stride * 2^k px of it.
std::vector<cv::Mat> minPyramid(const cv::Mat& carve_depth, int levels);

}  // namespace gf
