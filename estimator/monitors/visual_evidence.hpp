// Visual evidence for the motion classifier and the init-mode decision, from the landmarks of
// the sliding window (RGB-D features):
//   - parallax between two frames over the landmarks seen in both that have a valid camera
//     depth in at least one of the two views. The MEDIAN (px at focal 600) is the visual vote's
//     statistic: a minority of features on walking people cannot make a parked robot "move",
//     and the static fixed-pattern "corners" of a covered / black image (no depth) cannot make
//     a driving robot "still".
//   - usable features of a frame: observations with a valid camera depth. An occluded lens or
//     a textureless view gives none; the init decision counts these, not raw corners.
#pragma once

#include "estimator/backend/feature_manager.hpp"

namespace gf {

struct ParallaxStats {
  double median_px = 0;  // median |xy1_a - xy1_b| * focal, px at focal 600
  double mean_px = 0;    // mean of the same, px at focal 600
  int n = 0;             // landmarks behind the statistic
};

/// Parallax between frames a and b over landmarks with a depth in [min_depth_m, max_depth_m]
/// in a or b. focal: the reference focal length the pixel values refer to (600).
ParallaxStats visualParallax(const FeatureManager& fm, FrameId a, FrameId b, double min_depth_m,
                             double max_depth_m, double focal = 600.0);

/// Observations of `frame` with a camera depth in [min_depth_m, max_depth_m] whose landmark was
/// seen in at least min_track - 1 window frames before `frame` (1: every observation).
int usableFeatures(const FeatureManager& fm, FrameId frame, double min_depth_m, double max_depth_m,
                   int min_track = 1);

}  // namespace gf
