// Depth validation (Ground-Fusion): an RGB-D depth reading is used only inside
// [min_depth_m, max_depth_m] (landmarks without a valid reading are triangulated by the feature
// manager). When the anchor's camera depth agrees with the two-view triangulated depth (widest
// baseline observation in the window, current poses) within agree_sigmas * sigma(d) (+ a floor),
// the landmark's inverse depth is held constant at 1 / camera depth in the next solve.
// Re-evaluated every frame (Landmark::depth_fixed is not sticky).
#pragma once

#include "estimator/backend/feature_manager.hpp"

namespace gf {

struct DepthValidationOptions {
  double min_depth_m = 0.1, max_depth_m = 10.0;  // valid camera depth, m
  double agree_sigmas = 3.0;        // agreement in camera-depth stds (k d^2 + c)
  double depth_noise_k = 0.0025;    // 1/m
  double depth_noise_c = 0.003;     // m
  double min_parallax_deg = 3.0;    // triangulation baseline angle needed, deg
};

struct DepthValidationResult {
  int validated = 0;   // landmarks held constant
  int disagreed = 0;   // triangulable, but camera and triangulated depth disagree
  int out_of_range = 0;  // anchor depth reading outside [min, max]
};

/// Two-view depth of the anchor bearing (m) from observation k; <= 0 when degenerate.
double triangulateAnchorDepth(const Landmark& l, std::size_t k, const CameraPoses& T_w_c,
                              double* angle_deg);

DepthValidationResult validateDepths(FeatureManager& fm, const CameraPoses& T_w_c,
                                     const DepthValidationOptions& o);

}  // namespace gf
