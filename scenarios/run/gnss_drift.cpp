// ENU drift of the GNSS fusion against local estimators placed in ENU by their first pose, and
// the metrics.gnss assembly (gnss_eval.hpp).
#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "scenarios/run/gnss_eval.hpp"

namespace gf {
namespace {

Eigen::Matrix3d rotZ(double yaw) { return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

/// Horizontal path length of the truth over [t0, t1], m.
double truthDistance(const std::vector<StampedPose>& truth, double t0, double t1) {
  double d = 0;
  Pose prev;
  if (!truthPoseAt(truth, t0, prev)) return 0;
  for (const auto& s : truth) {
    if (s.t <= t0) continue;
    if (s.t >= t1) break;
    d += (s.T.p - prev.p).head<2>().norm();
    prev = s.T;
  }
  Pose last;
  if (truthPoseAt(truth, t1, last)) d += (last.p - prev.p).head<2>().norm();
  return d;
}

struct Placement {
  bool ok = false;
  double yaw = 0;                                  // rad, local -> ENU
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // m
};

/// ENU placement of a local trajectory from its first pose at or after t0 (s): the truth's
/// position and yaw there.
Placement placementAt(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& traj, double t0) {
  Placement p;
  Pose gt;
  const auto it = std::find_if(traj.begin(), traj.end(), [&](const StampedPose& s) { return s.t >= t0; });
  if (it == traj.end() || !truthPoseAt(truth, it->t, gt)) return p;
  const Eigen::Matrix3d R = gt.q.toRotationMatrix() * it->T.q.toRotationMatrix().transpose();
  p.yaw = std::atan2(R(1, 0), R(0, 0));
  p.offset = gt.p - rotZ(p.yaw) * it->T.p;
  p.ok = true;
  return p;
}

Placement firstPosePlacement(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& traj) {
  return traj.empty() ? Placement{} : placementAt(truth, traj, traj.front().t);
}

/// Horizontal error (m) of the first pose at or after t and of the last at or before t.
bool errorsAt(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& traj, double t0, double t1,
              const Placement& p, double* e0, double* e1) {
  const auto err = [&](const StampedPose& s, double* e) {
    Pose gt;
    if (!truthPoseAt(truth, s.t, gt)) return false;
    *e = (rotZ(p.yaw) * s.T.p + p.offset - gt.p).head<2>().norm();
    return true;
  };
  const auto a = std::find_if(traj.begin(), traj.end(), [&](const StampedPose& s) { return s.t >= t0; });
  const auto b = std::find_if(traj.rbegin(), traj.rend(), [&](const StampedPose& s) { return s.t <= t1; });
  return a != traj.end() && b != traj.rend() && a->t < b->t && err(*a, e0) && err(*b, e1);
}

Measured driftPct(const HorizontalErrors& h, double distance_m) {
  return h.rmse_m && distance_m > 0 ? Measured(100.0 * *h.rmse_m / distance_m) : Measured();
}

nlohmann::json toJson(const HorizontalErrors& h, const Measured& drift_pct) {
  return {{"h_rmse_m", gf::toJson(h.rmse_m)}, {"h_final_m", gf::toJson(h.final_m)}, {"poses", h.poses},
          {"h_drift_pct", gf::toJson(drift_pct)}};
}

/// Error growth of one placed trajectory over [t0, t1].
struct Growth {
  Measured start_m, end_m, growth_m;
  nlohmann::json toJson() const {
    if (!growth_m) return {{"growth_m", nullptr}, {"error", "no poses across the window"}};
    return {{"h_error_start_m", *start_m}, {"h_error_end_m", *end_m}, {"growth_m", *growth_m}};
  }
};

}  // namespace

HorizontalErrors horizontalErrors(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& traj,
                                  double t0, double t1, double yaw_rad, const Eigen::Vector3d& offset) {
  const Eigen::Matrix3d R = rotZ(yaw_rad);
  double sq = 0, last = 0;
  int n = 0;
  for (const auto& s : traj) {
    Pose gt;
    if (s.t < t0 || s.t > t1 || !truthPoseAt(truth, s.t, gt)) continue;
    last = (R * s.T.p + offset - gt.p).head<2>().norm();
    sq += last * last;
    ++n;
  }
  if (n == 0) return {};
  return {std::sqrt(sq / n), last, n};
}

CompareFigures enuDriftMetrics(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est_enu,
                               const NamedTrajectories& locals) {
  CompareFigures f;
  nlohmann::json& out = f.detail;
  out = {{"h_drift_pct", nullptr}};
  if (est_enu.empty() || truth.empty()) {
    out["error"] = est_enu.empty() ? "no ENU trajectory (GNSS fusion never initialized)" : "no ground truth";
    return f;
  }
  double t0 = std::max(est_enu.front().t, truth.front().t), t1 = std::min(est_enu.back().t, truth.back().t);
  for (const auto& [name, traj] : locals)
    if (!traj.empty()) t0 = std::max(t0, traj.front().t), t1 = std::min(t1, traj.back().t);
  const double dist = t1 > t0 ? truthDistance(truth, t0, t1) : 0.0;
  out["span_s"] = {t0, t1};
  out["distance_m"] = dist;
  const HorizontalErrors est = horizontalErrors(truth, est_enu, t0, t1, 0.0, Eigen::Vector3d::Zero());
  f.estimator = driftPct(est, dist);
  out["estimator"] = toJson(est, f.estimator);
  out["h_drift_pct"] = gf::toJson(f.estimator);
  out["baselines"] = nlohmann::json::object();
  for (const auto& [name, traj] : locals) {
    const Placement p = firstPosePlacement(truth, traj);
    const HorizontalErrors h = p.ok ? horizontalErrors(truth, traj, t0, t1, p.yaw, p.offset) : HorizontalErrors{};
    const Measured drift = driftPct(h, dist);
    nlohmann::json b = toJson(h, drift);
    if (!p.ok) b["error"] = "empty or outside the truth";
    b["placement"] = "first pose: truth position and yaw at its first stamp";
    if (p.ok) b["placed_at_s"] = traj.front().t;
    out["baselines"][name] = b;
    f.baselines[name] = drift;
  }
  return f;
}

CompareFigures errorGrowthMetrics(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est_enu,
                                  const NamedTrajectories& locals, double t0, double t1) {
  CompareFigures f;
  nlohmann::json& out = f.detail;
  out = {{"window_s", {t0, t1}}, {"baselines", nlohmann::json::object()}};
  const auto one = [&](const std::vector<StampedPose>& traj, const Placement& p) {
    double e0 = 0, e1 = 0;
    if (!p.ok || !errorsAt(truth, traj, t0, t1, p, &e0, &e1)) return Growth{};
    return Growth{e0, e1, e1 - e0};
  };
  // The estimator is placed like the baselines (truth position and yaw at the window start), so
  // its growth and theirs start from the same zero error; its error as it is comes beside it.
  Placement enu;
  enu.ok = true;  // already in ENU
  const Growth est = one(est_enu, placementAt(truth, est_enu, t0));
  f.estimator = est.growth_m;
  out["estimator"] = est.toJson();
  out["estimator"]["placement"] = "truth position and yaw at the window start";
  out["estimator"]["as_is"] = one(est_enu, enu).toJson();
  for (const auto& [name, traj] : locals) {
    const Growth g = one(traj, placementAt(truth, traj, t0));
    nlohmann::json b = g.toJson();
    b["placement"] = "truth position and yaw at the window start";
    out["baselines"][name] = b;
    f.baselines[name] = g.growth_m;
  }
  return f;
}

GnssFigures gnssMetrics(const Scenario& s, const std::vector<Event>& events, const std::vector<StampedPose>& truth,
                        const std::vector<StampedPose>& est_enu, const NamedTrajectories& baselines) {
  const GnssCheck& c = s.checks.gnss;
  GnssFigures out;
  out.lowspeed = lowSpeedGatingMetrics(events, truth, c.lowspeed_mps);
  out.nlos = nlosRejectionMetrics(events, s.sim.gnss.truth_log.get());
  out.outage = outageEventMetrics(events, s.sim.gnss.truth_log.get(),
                                     {c.outage_max_sats, c.outage_min_elevation_deg, c.outage_min_s,
                                      1.0 / s.sim.camera.rate_hz});  // events come with camera frames
  std::vector<std::string> names = c.drift_must_beat;
  if (std::find(names.begin(), names.end(), "no_gnss") == names.end()) names.push_back("no_gnss");
  const auto named = [&](const std::vector<std::string>& keep) {  // the baselines listed in keep
    NamedTrajectories sel;
    for (const auto& [name, traj] : baselines)
      if (std::find(keep.begin(), keep.end(), name) != keep.end()) sel.emplace_back(name, traj);
    return sel;
  };
  out.enu_drift = enuDriftMetrics(truth, est_enu, named(names));
  if (c.growth_t0_s >= 0)
    out.growth = errorGrowthMetrics(truth, est_enu, named(c.growth_must_beat),
                                       c.growth_t0_s, c.growth_t1_s);
  return out;
}

}  // namespace gf
