#include "estimator/monitors/consistency_check.hpp"

#include <algorithm>

namespace gf {

ConsistencyResult checkConsistency(const FeatureManager& fm, const CameraPoses& T_w_c,
                                   const ConsistencyOptions& o) {
  ConsistencyResult r;
  for (const auto& kv : fm.landmarks()) {
    const Landmark& l = kv.second;
    if (!l.initialised || static_cast<int>(l.obs.size()) < std::max(2, o.min_obs) || !T_w_c.count(l.anchor())) continue;
    const Eigen::Vector3d P_w = fm.worldPoint(l, T_w_c);
    double reproj = 0, err3d = 0;
    int n = 0, n3d = 0;
    for (std::size_t k = 1; k < l.obs.size(); ++k) {
      auto it = T_w_c.find(l.obs[k].frame);
      if (it == T_w_c.end()) continue;
      const Eigen::Vector3d P_c = it->second.inverse() * P_w;
      reproj += P_c.z() > 1e-6 ? 600.0 * (P_c.head<2>() / P_c.z() - l.obs[k].xy1.head<2>()).norm() : 1e3;
      ++n;
      const double d = l.obs[k].depth_m;
      if (d >= o.min_depth_m && d <= o.max_depth_m) {
        err3d += (it->second * (l.obs[k].xy1 * d) - P_w).norm();
        ++n3d;
      }
    }
    if (n + 1 < o.min_obs) continue;
    ++r.checked;
    r.judged.push_back(l.id);
    reproj /= n;
    r.max_reproj_px = std::max(r.max_reproj_px, reproj);
    if (reproj > o.reproj_px || (n3d > 0 && err3d / n3d > o.err3d_m)) r.dynamic.push_back(l.id);
  }
  return r;
}

}  // namespace gf
