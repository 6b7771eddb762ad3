// Keyframe policy (VINS-style): when a new frame arrives, the second-newest window frame is a
// keyframe when its mean parallax against the third-newest is large enough, or when tracking
// is weak (few continued features, or many new ones). A keyframe makes the window drop its
// oldest frame (marginalized); otherwise the second-newest is dropped.
#pragma once

#include "estimator/backend/estimator_options.hpp"
#include "estimator/backend/feature_manager.hpp"

namespace gf {

struct KeyframeDecision {
  bool keyframe = true;
  double parallax_px = 0;  // mean parallax, px at focal 600
  int n_common = 0;        // landmarks seen in both frames
  const char* reason = "window_filling";
};

/// prev2 / prev1: third- and second-newest frame ids; n_tracked / n_new: of the new frame.
KeyframeDecision decideKeyframe(const FeatureManager& fm, FrameId prev2, FrameId prev1,
                                int n_tracked, int n_new, const EstimatorOptions& o);

}  // namespace gf
