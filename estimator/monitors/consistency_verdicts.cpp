#include "estimator/monitors/consistency_verdicts.hpp"

#include <unordered_set>

namespace gf {

std::vector<FeatureVerdict> consistencyVerdicts(const FeatureManager& fm, const ConsistencyResult& r,
                                                FrameId newest,
                                                const std::unordered_map<FrameId, TimeNs>& frame_t) {
  const std::unordered_set<int> judged(r.judged.begin(), r.judged.end());
  const std::unordered_set<int> dynamic(r.dynamic.begin(), r.dynamic.end());
  std::vector<FeatureVerdict> out;
  for (const auto& [id, l] : fm.landmarks()) {
    if (l.obs.empty()) continue;
    const LandmarkObs& o = l.obs.back();  // increasing frame id: the newest observation
    const bool in_newest = o.frame == newest;
    const bool was_judged = judged.count(id) > 0;
    if (!in_newest && !was_judged) continue;
    const auto t = frame_t.find(o.frame);
    if (t == frame_t.end()) continue;
    FeatureVerdict v;
    v.id = id;
    v.t_ns = t->second;
    v.u = o.uv.x();
    v.v = o.uv.y();
    v.n_obs = static_cast<int>(l.obs.size());
    v.judged = was_judged;
    v.dynamic = dynamic.count(id) > 0;
    out.push_back(v);
  }
  return out;
}

}  // namespace gf
