#include "estimator/monitors/consistency_check.hpp"

#include <algorithm>

namespace gf {
namespace {

// Errors of a landmark's observations (all but the reference one) against a world point.
struct ObsErrors {
  double reproj = 0, err3d = 0;  // sums: px at focal 600, m
  int n = 0, n3d = 0;
};

bool depthValid(double d, const ConsistencyOptions& o) {
  return d >= o.min_depth_m && d <= o.max_depth_m;
}

ObsErrors errorsAgainst(const Landmark& l, const CameraPoses& T_w_c, const Eigen::Vector3d& P_w,
                        std::size_t ref, const ConsistencyOptions& o) {
  ObsErrors e;
  for (std::size_t k = 0; k < l.obs.size(); ++k) {
    if (k == ref) continue;
    auto it = T_w_c.find(l.obs[k].frame);
    if (it == T_w_c.end()) continue;
    const Eigen::Vector3d P_c = it->second.inverse() * P_w;
    e.reproj += P_c.z() > 1e-6 ? 600.0 * (P_c.head<2>() / P_c.z() - l.obs[k].xy1.head<2>()).norm() : 1e3;
    ++e.n;
    const double d = l.obs[k].depth_m;
    if (!depthValid(d, o)) continue;
    e.err3d += (it->second * (l.obs[k].xy1 * d) - P_w).norm();
    ++e.n3d;
  }
  return e;
}

// Reference point of a landmark: its estimate, or (not initialised) its first RGB-D reading.
bool referencePoint(const FeatureManager& fm, const Landmark& l, const CameraPoses& T_w_c,
                    const ConsistencyOptions& o, Eigen::Vector3d* P_w, std::size_t* ref) {
  if (l.initialised) {
    if (!T_w_c.count(l.anchor())) return false;
    *P_w = fm.worldPoint(l, T_w_c);
    *ref = 0;
    return true;
  }
  if (!o.judge_uninitialised) return false;
  for (std::size_t k = 0; k < l.obs.size(); ++k) {
    auto it = T_w_c.find(l.obs[k].frame);
    const double d = l.obs[k].depth_m;
    if (it == T_w_c.end() || !depthValid(d, o)) continue;
    *P_w = it->second * (l.obs[k].xy1 * d);
    *ref = k;
    return true;
  }
  return false;
}

}  // namespace

ConsistencyResult checkConsistency(const FeatureManager& fm, const CameraPoses& T_w_c,
                                   const ConsistencyOptions& o) {
  ConsistencyResult r;
  struct Judged {
    int id;
    double reproj;
    bool far3d;
  };
  std::vector<Judged> judged;
  for (const auto& kv : fm.landmarks()) {
    const Landmark& l = kv.second;
    if (static_cast<int>(l.obs.size()) < std::max(2, o.min_obs)) continue;
    Eigen::Vector3d P_w;
    std::size_t ref = 0;
    if (!referencePoint(fm, l, T_w_c, o, &P_w, &ref)) continue;
    const ObsErrors e = errorsAgainst(l, T_w_c, P_w, ref, o);
    if (e.n == 0 || e.n + 1 < o.min_obs) continue;
    judged.push_back({l.id, e.reproj / e.n, e.n3d > 0 && e.err3d / e.n3d > o.err3d_m});
  }
  r.checked = static_cast<int>(judged.size());
  r.threshold_px = o.reproj_px;
  if (!judged.empty()) {
    std::vector<double> res;
    res.reserve(judged.size());
    for (const Judged& j : judged) res.push_back(j.reproj);
    auto mid = res.begin() + static_cast<std::ptrdiff_t>(res.size() / 2);
    std::nth_element(res.begin(), mid, res.end());
    r.median_reproj_px = *mid;
    if (o.median_k > 0)
      r.threshold_px = std::clamp(o.median_k * r.median_reproj_px, std::min(o.reproj_min_px, o.reproj_px), o.reproj_px);
  }
  for (const Judged& j : judged) {
    r.judged.push_back(j.id);
    r.max_reproj_px = std::max(r.max_reproj_px, j.reproj);
    if (j.reproj > r.threshold_px || j.far3d) r.dynamic.push_back(j.id);
  }
  return r;
}

}  // namespace gf
