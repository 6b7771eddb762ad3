#include "scenarios/report/report.hpp"

#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "estimator/io/atomic_file.hpp"
#include "scenarios/report/plots.hpp"

namespace gf {
namespace {

const int kColors[] = {0xd62728, 0x2ca02c, 0xff7f0e, 0x9467bd, 0x8c564b, 0xe377c2, 0x17becf};

std::vector<Eigen::Vector2d> xyOf(const std::vector<StampedPose>& traj) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(traj.size());
  for (const auto& p : traj) out.emplace_back(p.T.p.x(), p.T.p.y());
  return out;
}

std::vector<Eigen::Vector2d> errorOverTime(const eval::EvalResult& r) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(r.est_aligned.size());
  for (std::size_t i = 0; i < r.est_aligned.size(); ++i)
    out.emplace_back(r.est_aligned[i].t, (r.est_aligned[i].T.p - r.gt_matched[i].T.p).norm());
  return out;
}

std::string num(const nlohmann::json& v, const char* fmtstr = "{:.4g}") {
  if (v.is_number()) return fmt::format(fmt::runtime(fmtstr), v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return "—";
}

}  // namespace

void writePlots(const std::string& run_dir, const RunRecord& rec, const eval::EvalResult& est,
                const std::vector<std::pair<std::string, eval::EvalResult>>& baselines) {
  const std::string dir = run_dir + "/plots";
  std::filesystem::create_directories(dir);
  std::vector<PlotSeries> traj{{"ground truth", xyOf(rec.truth), 0x000000},
                               {"estimator (aligned)", xyOf(est.est_aligned), 0x1f77b4}};
  std::vector<PlotSeries> err{{"estimator", errorOverTime(est), 0x1f77b4}};
  for (std::size_t i = 0; i < baselines.size(); ++i) {
    const int c = kColors[i % 7];
    traj.push_back({baselines[i].first, xyOf(baselines[i].second.est_aligned), c});
    err.push_back({baselines[i].first, errorOverTime(baselines[i].second), c});
  }
  writeLinePlot(dir + "/trajectory_xy.png", "Trajectories, top view (aligned)", "x [m]", "y [m]", traj, true);
  writeLinePlot(dir + "/ate_over_time.png", "Position error after alignment", "t [s]", "error [m]", err, false);
}

std::string checkStatus(const nlohmann::json& c) {
  if (c.contains("status") && c["status"].is_string()) return c["status"].get<std::string>();
  return c.value("passed", false) ? "passed" : "failed";
}

void writeReport(const std::string& path, const Scenario& s, const nlohmann::json& r, bool with_plots) {
  std::ostringstream o;
  const nlohmann::json& validity = r["validity"];
  const bool invalid = validity["valid"] == false;
  o << "# Scenario `" << s.name << "`" << (s.quick ? " (quick)" : "") << "\n\n"
    << s.description << "\n\n"
    << "**Verdict: " << (invalid ? "INVALID" : r["passed"].get<bool>() ? "PASSED" : "FAILED") << "**"
    << (r.value("not_measured", 0) > 0 ? fmt::format(" ({} checks not measured)", r.value("not_measured", 0)) : "")
    << "  (seed " << s.sim.seed
    << ", world `" << s.world << "`, " << s.sim.duration_s << " s"
    << (s.gating ? "" : ", non-gating: " + s.gating_reason) << ")\n\n"
    << "## Physical validity\n\n"
    << (!validity["measured"].get<bool>() ? "Not measured (a recorded dataset without validity.json).\n"
        : invalid ? "The world did not do what the scenario declares; the checks below are not a verdict:\n"
                  : "Valid: no unplanned contact, never stuck, every physical fault had an effect.\n");
  for (const auto& p : validity["problems"]) o << "- " << p.get<std::string>() << "\n";
  for (const auto& e : validity["fault_effects"]) o << "- " << e.get<std::string>() << "\n";
  o << "\n## Checks\n\n| check | value | bound | result | detail |\n|---|---|---|---|---|\n";
  for (const auto& c : r["checks"])
    o << "| " << c["name"].get<std::string>() << " | " << num(c["value"]) << " | " << num(c["bound"])
      << " | " << (checkStatus(c) == "not_measured" ? "not measured" : c["passed"].get<bool>() ? "pass" : "**FAIL**")
      << " | " << c["detail"].get<std::string>() << " |\n";
  o << "\n## Metrics\n\n| metric | value |\n|---|---|\n";
  for (const auto& [k, v] : r["metrics"].items()) o << "| " << k << " | " << num(v) << " |\n";
  o << "\n## Baselines (same measurements, same alignment)\n\n| baseline | ATE RMSE [m] | drift [%] |\n|---|---|---|\n";
  o << "| **estimator** | " << num(r["metrics"]["ate_rmse_m"]) << " | " << num(r["metrics"]["drift_pct"]) << " |\n";
  for (const auto& [k, v] : r["baselines"].items())
    o << "| " << k << " | " << num(v["ate_rmse_m"]) << " | " << num(v["drift_pct"]) << " |\n";
  o << "\n## Gauges (ATE RMSE [m] / rotation ATE [deg]; ill-posed fits marked)\n\n"
       "| trajectory | posyaw (4-DoF) | se3 (6-DoF) |\n|---|---|---|\n";
  const auto gauge = [&](const nlohmann::json& a) {
    std::string cells;
    for (const char* m : {"posyaw", "se3"}) {
      const nlohmann::json& g = a.contains(m) ? a[m] : nlohmann::json::object();
      cells += " | " + num(g.value("ate_rmse_m", nlohmann::json())) + " / " + num(g.value("ate_rot_rmse_deg", nlohmann::json())) +
               (g.contains("alignment_ill_posed") && g["alignment_ill_posed"] == true ? " (ill-posed)" : "");
    }
    return cells + " |\n";
  };
  if (r["metrics"].contains("ate_by_alignment")) o << "| **estimator**" << gauge(r["metrics"]["ate_by_alignment"]);
  for (const auto& [k, v] : r["baselines"].items())
    if (v.contains("ate_by_alignment")) o << "| " << k << gauge(v["ate_by_alignment"]);
  o << "\n## Timing\n\n| measure | value |\n|---|---|\n";
  for (const auto& [k, v] : r["timing"].items()) o << "| " << k << " | " << num(v) << " |\n";
  if (with_plots) {
    o << "\n## Plots\n\n![trajectories](plots/trajectory_xy.png)\n\n![error](plots/ate_over_time.png)\n";
    const auto timeline = std::filesystem::path(path).parent_path() / "plots" / "timeline.png";
    if (std::filesystem::exists(timeline))
      o << "\n![timeline: error, features, detections (fault windows shaded), motion statistics](plots/timeline.png)\n";
    else
      o << "\n(No timeline figure: it needs Debian's python3-matplotlib and tools/plot_run.py.)\n";
  }
  o << "\nFiles: `trajectory.tum`, `groundtruth.tum` (TUM, body frame), `events.jsonl`, `faults.jsonl`, "
       "`results.json`, `scenario.effective.yaml`, `estimator.effective.json`.\n";
  writeFileAtomically(path, [&](std::ostream& out) { out << o.str(); });
}

}  // namespace gf
