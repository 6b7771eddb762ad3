// Moving-consistency check (Ground-Fusion): features on moving objects (walking people) do not
// agree with the robot's own motion. Before each solve, every initialised landmark is predicted
// into its window observations with the optimized window poses and the IMU/wheel-propagated
// pose of the newest frame:
//   mean reprojection residual over its observations > reproj_px (px at focal 600, i.e.
//   reproj_px * fx / 600 pixels of this camera), or
//   mean 3-D distance between the landmark and its RGB-D back-projections > err3d_m
//   -> dynamic: removed before the optimization.
// Relative mode (median_k > 0): the bound is median_k times the median residual of the judged
// landmarks in this check, clamped to [reproj_min_px, reproj_px]. The median is the frame's
// common prediction error (newest pose propagated, not solved; most landmarks are static): in
// a still indoor view it is about 1 px and a walker 6 px off stands out; outdoors, turning,
// it is about 2 px and the fixed bound holds.
// A landmark not initialised yet (no anchor depth, triangulation failed) is judged with the
// back-projection of its first RGB-D reading as the point (#7: such walker tracks reached the
// solve unjudged).
#pragma once

#include <vector>

#include "estimator/backend/feature_manager.hpp"

namespace gf {

struct ConsistencyOptions {
  double reproj_px = 10.0;  // mean reprojection residual, px at focal 600 (upper bound if relative)
  double median_k = 0;      // > 0: bound = median_k * median residual, within [reproj_min_px, reproj_px]
  double reproj_min_px = 6.0;  // lower clamp of the relative bound, px at focal 600
  double err3d_m = 2.0;     // mean 3-D error of the depth back-projections, m
  double min_depth_m = 0.1, max_depth_m = 10.0;  // depth readings used for the 3-D test, m
  bool judge_uninitialised = false;  // judge not-initialised landmarks from an RGB-D reading
  int min_obs = 3;          // landmarks with fewer observations (anchor included) are not judged
};

struct ConsistencyResult {
  int checked = 0;                // landmarks with >= 1 observation besides the anchor
  std::vector<int> dynamic;       // landmark ids judged dynamic
  std::vector<int> judged;        // landmark ids judged (the `checked` ones), dynamic or not
  double max_reproj_px = 0;       // largest mean residual seen, px at focal 600
  double median_reproj_px = 0;    // median of the judged landmarks' mean residuals, px at focal 600
  double threshold_px = 0;        // the bound applied, px at focal 600
};

ConsistencyResult checkConsistency(const FeatureManager& fm, const CameraPoses& T_w_c,
                                   const ConsistencyOptions& o);

}  // namespace gf
