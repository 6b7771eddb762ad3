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

/// ENU placement of a local trajectory from its first pose: the truth's position and yaw there.
Placement firstPosePlacement(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& traj) {
  Placement p;
  Pose gt;
  if (traj.empty() || !truthPoseAt(truth, traj.front().t, gt)) return p;
  const Eigen::Matrix3d R = gt.q.toRotationMatrix() * traj.front().T.q.toRotationMatrix().transpose();
  p.yaw = std::atan2(R(1, 0), R(0, 0));
  p.offset = gt.p - rotZ(p.yaw) * traj.front().T.p;
  p.ok = true;
  return p;
}

void addDriftPct(nlohmann::json& j, double distance_m) {
  j["h_drift_pct"] = j["h_rmse_m"].is_number() && distance_m > 0
                         ? nlohmann::json(100.0 * j["h_rmse_m"].get<double>() / distance_m)
                         : nlohmann::json();
}

}  // namespace

nlohmann::json horizontalErrors(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& traj,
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
  if (n == 0) return {{"h_rmse_m", nullptr}, {"h_final_m", nullptr}, {"poses", 0}};
  return {{"h_rmse_m", std::sqrt(sq / n)}, {"h_final_m", last}, {"poses", n}};
}

nlohmann::json enuDriftMetrics(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est_enu,
                               const NamedTrajectories& locals) {
  nlohmann::json out = {{"h_drift_pct", nullptr}};
  if (est_enu.empty() || truth.empty()) {
    out["error"] = est_enu.empty() ? "no ENU trajectory (GNSS fusion never initialized)" : "no ground truth";
    return out;
  }
  double t0 = std::max(est_enu.front().t, truth.front().t), t1 = std::min(est_enu.back().t, truth.back().t);
  for (const auto& [name, traj] : locals)
    if (!traj.empty()) t0 = std::max(t0, traj.front().t), t1 = std::min(t1, traj.back().t);
  const double dist = t1 > t0 ? truthDistance(truth, t0, t1) : 0.0;
  out["span_s"] = {t0, t1};
  out["distance_m"] = dist;
  out["estimator"] = horizontalErrors(truth, est_enu, t0, t1, 0.0, Eigen::Vector3d::Zero());
  addDriftPct(out["estimator"], dist);
  out["h_drift_pct"] = out["estimator"]["h_drift_pct"];
  out["baselines"] = nlohmann::json::object();
  for (const auto& [name, traj] : locals) {
    const Placement p = firstPosePlacement(truth, traj);
    nlohmann::json b = p.ok ? horizontalErrors(truth, traj, t0, t1, p.yaw, p.offset)
                            : nlohmann::json{{"h_rmse_m", nullptr}, {"error", "empty or outside the truth"}};
    b["placement"] = "first pose: truth position and yaw at its first stamp";
    if (p.ok) b["placed_at_s"] = traj.front().t;
    addDriftPct(b, dist);
    out["baselines"][name] = b;
  }
  return out;
}

nlohmann::json gnssMetrics(const Scenario& s, const std::vector<Event>& events, const std::vector<StampedPose>& truth,
                           const std::vector<StampedPose>& est_enu, const NamedTrajectories& baselines) {
  nlohmann::json out = lowSpeedGatingMetrics(events, truth, s.checks.gnss.lowspeed_mps);
  out.update(nlosRejectionMetrics(events, s.sim.gnss.truth_log.get()));
  std::vector<std::string> names = s.checks.gnss.drift_must_beat;
  if (std::find(names.begin(), names.end(), "no_gnss") == names.end()) names.push_back("no_gnss");
  NamedTrajectories locals;
  for (const auto& [name, traj] : baselines)
    if (std::find(names.begin(), names.end(), name) != names.end()) locals.emplace_back(name, traj);
  out["enu_drift"] = enuDriftMetrics(truth, est_enu, locals);
  return out;
}

}  // namespace gf
