#include "scenarios/eval/association.hpp"

#include <algorithm>
#include <cmath>

namespace gf::eval {

Association associate(const std::vector<StampedPose>& gt, const std::vector<StampedPose>& est,
                      double max_dt) {
  Association a;
  if (gt.empty()) return a;
  const auto later = [](const StampedPose& p, double t) { return p.t < t; };
  for (const StampedPose& e : est) {
    // k: first gt sample at or after e.t.
    const auto it = std::lower_bound(gt.begin(), gt.end(), e.t, later);
    const std::size_t k = static_cast<std::size_t>(it - gt.begin());
    const double d_after = k < gt.size() ? gt[k].t - e.t : INFINITY;
    const double d_before = k > 0 ? e.t - gt[k - 1].t : INFINITY;
    if (std::min(d_after, d_before) > max_dt) continue;
    StampedPose g;
    g.t = e.t;
    if (d_after == 0.0) {
      g.T = gt[k].T;
    } else if (k > 0 && k < gt.size()) {
      const double s = d_before / (gt[k].t - gt[k - 1].t);
      g.T = interpolate(gt[k - 1].T, gt[k].T, s);
      ++a.interpolated;
    } else {
      g.T = (k == 0 ? gt.front() : gt.back()).T;
    }
    a.gt.push_back(g);
    a.est.push_back(e);
  }
  return a;
}

}  // namespace gf::eval
