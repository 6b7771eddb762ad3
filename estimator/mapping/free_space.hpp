// Free-space carving: a keyframe's depth image says the space in front of each measured
// surface is empty. Every map voxel that projects into the image and lies clearly in front of
// the measured depth there (depth > z + carve_margin_m + carve_depth_ratio * z) was seen
// through: its miss count grows. Walking people leave voxels that later views see through, so
// they stop being exported (misses > max_miss_ratio * hits) and are pruned.
// Conservative against edges: the depth used is the minimum over a (3 x carve_stride)^2 pixel
// neighbourhood, and any invalid pixel there means "unknown" (no carving).
#pragma once

#include <cstddef>

#include <opencv2/core.hpp>

#include "estimator/frontend/camera_model.hpp"
#include "estimator/mapping/map_options.hpp"
#include "estimator/mapping/voxel_map.hpp"
#include "estimator/types/pose.hpp"

namespace gf {

/// Min-pooled depth (m) on cells of `stride` pixels, then eroded over 3x3 cells: 0 where any
/// pixel of the neighbourhood has no depth. With no_return_m > 0 a pixel without depth counts
/// as a return at no_return_m instead. depth_mm: CV_16UC1. Returns CV_32FC1.
cv::Mat carvingDepth(const cv::Mat& depth_mm, int stride, float no_return_m = 0.f);

/// carvingDepth() of a keyframe with the options' stride; pixels without depth count as free
/// up to cam depth_max_m when o.carve_no_return.
cv::Mat carvingDepth(const cv::Mat& depth_mm, const CameraModel& cam, const MapOptions& o);

/// Counts one miss on each voxel seen through by this keyframe (camera pose T_w_c, pinhole
/// projection: distortion is ignored, within the carving tolerance). carve_depth: the
/// keyframe's carvingDepth(depth_mm, cam, o). Returns voxels touched.
std::size_t carveFreeSpace(VoxelMap& map, const cv::Mat& carve_depth, const CameraModel& cam,
                           const Pose& T_w_c, const MapOptions& o);

}  // namespace gf
