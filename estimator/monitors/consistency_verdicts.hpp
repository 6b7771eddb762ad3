// What the moving-consistency check decided about each landmark of one processed frame, for
// evaluation (e.g. against a moving-object segmentation): the landmark's newest observation
// (pixel and image time) and whether the check removed it. Read-only; the estimator keeps the
// verdicts of its newest processed frame (Estimator::lastConsistencyVerdicts()).
#pragma once

#include <unordered_map>
#include <vector>

#include "estimator/backend/feature_manager.hpp"
#include "estimator/monitors/consistency_check.hpp"

namespace gf {

struct FeatureVerdict {
  int id = -1;           // landmark id (= the tracker's feature/track id)
  TimeNs t_ns = 0;       // image time of the observation (u, v)
  double u = 0, v = 0;   // distorted pixel of the landmark's newest window observation, px
  int n_obs = 0;         // window observations of the landmark when the check ran (anchor incl.)
  bool judged = false;   // the check judged it (initialised, enough observations)
  bool dynamic = false;  // judged dynamic: removed before the solve
  bool in_solve = false; // entered the frame's solve (set by the estimator after it)
};

/// One verdict per landmark that has an observation in frame `newest` or that the check judged
/// (`r.judged`), in landmark id order; call before the dynamic landmarks are erased.
/// `frame_t` maps window frame ids to image times (ns); observations of frames not in it are
/// skipped.
std::vector<FeatureVerdict> consistencyVerdicts(const FeatureManager& fm, const ConsistencyResult& r,
                                                FrameId newest,
                                                const std::unordered_map<FrameId, TimeNs>& frame_t);

}  // namespace gf
