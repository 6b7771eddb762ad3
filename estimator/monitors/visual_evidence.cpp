#include "estimator/monitors/visual_evidence.hpp"

#include <algorithm>
#include <vector>

namespace gf {
namespace {

bool inRange(double d, double lo, double hi) { return d >= lo && d <= hi; }

}  // namespace

ParallaxStats visualParallax(const FeatureManager& fm, FrameId a, FrameId b, double min_depth_m,
                             double max_depth_m, double focal) {
  std::vector<double> par;
  for (const auto& kv : fm.landmarks()) {
    const LandmarkObs* oa = kv.second.find(a);
    const LandmarkObs* ob = oa ? kv.second.find(b) : nullptr;
    if (!ob) continue;
    if (!inRange(oa->depth_m, min_depth_m, max_depth_m) && !inRange(ob->depth_m, min_depth_m, max_depth_m))
      continue;
    par.push_back(focal * (oa->xy1 - ob->xy1).head<2>().norm());
  }
  ParallaxStats s;
  s.n = static_cast<int>(par.size());
  if (par.empty()) return s;
  double sum = 0;
  for (double p : par) sum += p;
  s.mean_px = sum / static_cast<double>(par.size());
  auto mid = par.begin() + static_cast<std::ptrdiff_t>(par.size() / 2);
  std::nth_element(par.begin(), mid, par.end());
  s.median_px = *mid;
  return s;
}

int usableFeatures(const FeatureManager& fm, FrameId frame, double min_depth_m, double max_depth_m,
                   int min_track) {
  int n = 0;
  for (const auto& kv : fm.landmarks()) {
    const LandmarkObs* o = kv.second.find(frame);
    if (!o || !inRange(o->depth_m, min_depth_m, max_depth_m)) continue;
    n += o - kv.second.obs.data() >= min_track - 1;  // obs sorted by frame: index = earlier views
  }
  return n;
}

}  // namespace gf
