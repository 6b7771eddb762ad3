// From one RGB-D keyframe to the points the map fuses: the depth filters (valid range, depth
// edges) and the per-voxel averaging of the keyframe's own points (its sub-map).
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "estimator/frontend/camera_model.hpp"
#include "estimator/mapping/map_options.hpp"
#include "estimator/types/measurements.hpp"
#include "estimator/types/pose.hpp"

namespace gf {

/// A point of a keyframe's sub-map: the mean of `weight` pixels, in the camera frame.
struct CloudPoint {
  Eigen::Vector3f p_c = Eigen::Vector3f::Zero();  // m, camera (optical) frame
  Eigen::Vector3f rgb = Eigen::Vector3f::Zero();  // mean colour R, G, B (0..255)
  float weight = 0;                               // pixels averaged
};

struct DepthFilterStats {
  std::size_t sampled = 0;       // pixels looked at (every stride-th)
  std::size_t no_depth = 0;      // depth 0 (invalid)
  std::size_t out_of_range = 0;  // outside [depth_min_m, depth_max_m]
  std::size_t edges = 0;         // rejected by the depth-edge filter
  std::size_t kept = 0;
};

/// Back-projection rays of the sampled pixels (undistorted normalized (x, y, 1)), computed once
/// per camera: index (v / stride) * cols + u / stride.
class RayTable {
 public:
  RayTable(const CameraModel& cam, int stride);
  const Eigen::Vector3f& ray(int u_idx, int v_idx) const { return rays_[v_idx * cols_ + u_idx]; }
  int cols() const { return cols_; }
  int rows() const { return rows_; }
  int stride() const { return stride_; }

 private:
  int cols_ = 0, rows_ = 0, stride_ = 1;
  std::vector<Eigen::Vector3f> rays_;
};

/// Pixels passing the filters, back-projected (camera frame, weight 1). rgb is BGR CV_8UC3,
/// depth CV_16UC1 in mm (0 invalid). Throws std::invalid_argument on a size/type mismatch.
std::vector<CloudPoint> extractPoints(const RgbdFrame& f, const RayTable& rays, const MapOptions& o,
                                      DepthFilterStats* stats = nullptr);

/// Averages points falling into the same world voxel (T_w_c maps them to the world, voxel
/// edge `voxel_m`): the keyframe's sub-map, still in the camera frame.
std::vector<CloudPoint> voxelAverage(const std::vector<CloudPoint>& pts, const Pose& T_w_c,
                                     double voxel_m);

}  // namespace gf
