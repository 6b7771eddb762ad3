#include "estimator/backend/keyframe_policy.hpp"

namespace gf {

KeyframeDecision decideKeyframe(const FeatureManager& fm, FrameId prev2, FrameId prev1,
                                int n_tracked, int n_new, const EstimatorOptions& o) {
  KeyframeDecision d;
  d.parallax_px = 600.0 * fm.meanParallax(prev2, prev1, &d.n_common);
  if (n_tracked < o.min_tracked_for_keyframe) {
    d.reason = "few_tracked";
  } else if (n_new > n_tracked / 2 && n_new > o.min_tracked_for_keyframe) {
    d.reason = "many_new";
  } else if (d.n_common == 0 || d.parallax_px >= o.keyframe_parallax_px) {
    d.reason = "parallax";
  } else {
    d.keyframe = false;
    d.reason = "low_parallax";
  }
  return d;
}

}  // namespace gf
