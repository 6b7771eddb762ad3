#include "scenarios/report/sweep_summary.hpp"

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "estimator/io/atomic_file.hpp"
#include "scenarios/report/plots.hpp"

namespace gf {
namespace {

std::string comboName(const SweepCombo& params) {
  std::string s;
  for (const auto& [k, v] : params) s += (s.empty() ? "" : " ") + k + "=" + v;
  return s.empty() ? "(default)" : s;
}

double numberOr(const nlohmann::json& r, const char* section, const char* key) {
  if (!r.is_object() || !r.contains(section) || !r[section].contains(key) || !r[section][key].is_number())
    return std::nan("");
  return r[section][key].get<double>();
}

double recallOf(const nlohmann::json& r, const std::string& det) {
  if (!r.is_object() || !r.contains("metrics") || !r["metrics"].contains("detections")) return std::nan("");
  const auto& d = r["metrics"]["detections"];
  if (!d.contains(det) || !d[det].contains("recall") || !d[det]["recall"].is_number()) return std::nan("");
  return d[det]["recall"].get<double>();
}

/// Mean, population std and max of the finite values (NaN when none).
struct Stats {
  int n = 0;
  double mean = std::nan(""), sd = std::nan(""), max = std::nan("");
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  double sum = 0, sum2 = 0, mx = -1e300;
  for (double x : v)
    if (std::isfinite(x)) { ++s.n; sum += x; sum2 += x * x; mx = std::max(mx, x); }
  if (s.n) { s.mean = sum / s.n; s.sd = std::sqrt(std::max(0.0, sum2 / s.n - s.mean * s.mean)); s.max = mx; }
  return s;
}

struct Group {
  SweepCombo params;
  std::vector<const SweepRun*> runs;
};

/// Combinations in grid order.
std::vector<Group> groups(const std::vector<SweepRun>& runs) {
  std::map<std::size_t, Group> by;
  for (const auto& r : runs) {
    auto& g = by[r.combo_index];
    g.params = r.params;
    g.runs.push_back(&r);
  }
  std::vector<Group> out;
  for (auto& [i, g] : by) out.push_back(g);
  return out;
}

std::set<std::string> detectionKeys(const std::vector<SweepRun>& runs) {
  std::set<std::string> keys;
  for (const auto& r : runs)
    if (r.results.is_object() && r.results.contains("metrics") && r.results["metrics"].contains("detections"))
      for (const auto& [k, v] : r.results["metrics"]["detections"].items()) keys.insert(k);
  return keys;
}

std::vector<double> column(const Group& g, const std::string& det) {
  std::vector<double> v;
  for (const auto* r : g.runs) v.push_back(det.empty() ? numberOr(r->results, "metrics", "ate_rmse_m") : recallOf(r->results, det));
  return v;
}

/// One-parameter numeric sweeps: mean and mean +- std curves over the parameter.
void writeCurves(const std::string& out_dir, const std::vector<Group>& gs, const std::set<std::string>& dets) {
  std::vector<double> x;
  for (const auto& g : gs) {
    if (g.params.size() != 1) return;
    try { x.push_back(std::stod(g.params[0].second)); } catch (const std::exception&) { return; }
  }
  if (x.size() < 2) return;
  auto curve = [&](const std::string& file, const std::string& title, const std::string& ylabel, const std::string& det) {
    PlotSeries mean{"mean", {}, 0x1f77b4}, lo{"mean - std", {}, 0xaec7e8}, hi{"mean + std", {}, 0xff7f0e};
    for (std::size_t i = 0; i < gs.size(); ++i) {
      const Stats s = stats(column(gs[i], det));
      if (!s.n) continue;
      mean.xy.emplace_back(x[i], s.mean);
      lo.xy.emplace_back(x[i], s.mean - s.sd);
      hi.xy.emplace_back(x[i], s.mean + s.sd);
    }
    writeLinePlot(out_dir + "/" + file, title, gs[0].params[0].first, ylabel, {mean, lo, hi}, false);
  };
  curve("sweep_ate.png", "ATE RMSE over seeds", "ATE RMSE [m]", "");
  int k = 0;
  for (const auto& d : dets) curve(fmt::format("sweep_recall_{}.png", k++), "recall " + d, "recall", d);
}

std::string table(const std::vector<Group>& gs, const std::set<std::string>& dets, std::size_t n_runs) {
  std::ostringstream md;
  md << "# Sweep summary\n\n" << n_runs << " runs.\n\n| combination | runs | pass rate | ATE mean [m] | ATE std [m] | ATE max [m] |";
  for (const auto& d : dets) md << " recall " << d << " (mean ± std) |";
  md << "\n|---|---|---|---|---|---|";
  for (std::size_t i = 0; i < dets.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& g : gs) {
    int pass = 0;
    for (const auto* r : g.runs) pass += (r->results.is_object() && r->results.value("passed", false)) ? 1 : 0;
    const Stats a = stats(column(g, ""));
    md << fmt::format("| {} | {} | {:.0f} % | {:.4f} | {:.4f} | {:.4f} |", comboName(g.params), g.runs.size(),
                      100.0 * pass / double(g.runs.size()), a.mean, a.sd, a.max);
    for (const auto& d : dets) {
      const Stats s = stats(column(g, d));
      md << (s.n ? fmt::format(" {:.3f} ± {:.3f} |", s.mean, s.sd) : std::string(" – |"));
    }
    md << "\n";
  }
  return md.str();
}

}  // namespace

void writeSweepSummary(const std::string& out_dir, const std::vector<SweepRun>& runs) {
  std::ostringstream csv;
  csv << "combination,seed,exit_code,passed,ate_rmse_m,init_time_s,frame_ms_p50\n";
  nlohmann::json j = nlohmann::json::array();
  for (const auto& r : runs) {
    const bool passed = r.results.is_object() && r.results.value("passed", false);
    csv << "\"" << comboName(r.params) << "\"," << r.seed << "," << r.exit_code << "," << (passed ? 1 : 0) << ","
        << numberOr(r.results, "metrics", "ate_rmse_m") << "," << numberOr(r.results, "metrics", "init_time_s")
        << "," << numberOr(r.results, "timing", "frame_ms_p50") << "\n";
    nlohmann::json params = nlohmann::json::array();
    for (const auto& [k, v] : r.params) params.push_back({k, v});
    j.push_back({{"combination", comboName(r.params)}, {"params", params}, {"combo_index", r.combo_index},
                 {"seed", r.seed}, {"exit_code", r.exit_code}, {"results", r.results}});
  }
  const auto gs = groups(runs);
  const auto dets = detectionKeys(runs);
  writeFileAtomically(out_dir + "/sweep.csv", [&](std::ostream& o) { o << csv.str(); });
  writeFileAtomically(out_dir + "/sweep.json", [&](std::ostream& o) { o << j.dump(2) << "\n"; });
  writeFileAtomically(out_dir + "/sweep.md", [&](std::ostream& o) { o << table(gs, dets, runs.size()); });
  writeCurves(out_dir, gs, dets);
}

}  // namespace gf
