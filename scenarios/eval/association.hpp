// Timestamp association of an estimate with ground truth. Each estimate pose is matched when a
// gt sample lies within max_dt of it (evo's criterion: nearest stamp, |Δt| ≤ max_diff); the
// gt pose is then taken AT the estimate time: lerp/slerp between the two gt samples that
// bracket it, or the nearest gt sample when the time lies outside the gt span.
#pragma once

#include <cstddef>
#include <vector>

#include "estimator/io/tum.hpp"

namespace gf::eval {

struct Association {
  std::vector<StampedPose> gt;   // gt at the matched estimate times (same size as est)
  std::vector<StampedPose> est;  // the matched estimate poses, in time order
  std::size_t interpolated = 0;  // how many gt poses were interpolated (vs taken as is)
};

/// Both inputs sorted by time (as readTum guarantees). max_dt in s, > 0.
Association associate(const std::vector<StampedPose>& gt, const std::vector<StampedPose>& est,
                      double max_dt);

}  // namespace gf::eval
