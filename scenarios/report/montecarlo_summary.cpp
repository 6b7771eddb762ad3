#include "scenarios/report/montecarlo_summary.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "estimator/io/atomic_file.hpp"
#include "scenarios/report/json_path.hpp"

namespace gf {
namespace {

bool invalidRun(const SuiteEntry& e) {
  const nlohmann::json* v = jsonAt(e.results, {"validity", "valid"});
  return v && v->is_boolean() && !v->get<bool>();
}

/// The figures beside the checks: name -> value of one run.
std::vector<std::pair<std::string, double>> figures(const nlohmann::json& r) {
  std::vector<std::pair<std::string, double>> out = {
      {"ATE posyaw [m]", jsonNumber(jsonAt(r, {"metrics", "ate_by_alignment", "posyaw", "ate_rmse_m"}))},
      {"ATE se3 [m]", jsonNumber(jsonAt(r, {"metrics", "ate_by_alignment", "se3", "ate_rmse_m"}))},
      {"coverage", jsonNumber(jsonAt(r, {"metrics", "coverage", "share"}))}};
  if (const nlohmann::json* d = jsonAt(r, {"metrics", "detections"}); d && d->is_object())
    for (const auto& [key, det] : d->items()) {
      out.emplace_back(key + " recall (frames)", jsonNumber(jsonAt(det, {"recall"})));
      out.emplace_back(key + " recall (events)", jsonNumber(jsonAt(det, {"event_recall"})));
      out.emplace_back(key + " false events/min", jsonNumber(jsonAt(det, {"false_events_per_min"})));
    }
  return out;
}

}  // namespace

Spread spreadOf(const std::vector<double>& v) {
  Spread s;
  double sum = 0;
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    s.min = s.count ? std::min(s.min, x) : x;
    s.max = s.count ? std::max(s.max, x) : x;
    sum += x;
    ++s.count;
  }
  if (s.count == 0) return s;
  s.mean = sum / s.count;
  double sq = 0;
  for (double x : v)
    if (std::isfinite(x)) sq += (x - s.mean) * (x - s.mean);
  s.std = s.count > 1 ? std::sqrt(sq / (s.count - 1)) : 0.0;
  return s;
}

std::string formatSpread(const Spread& s) {
  return s.count ? fmt::format("{:.4g} ± {:.2g}", s.mean, s.std) : std::string("—");
}

nlohmann::json monteCarloJson(const std::vector<SeededEntry>& entries, bool quick) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<const SeededEntry*>> by_file;
  for (const auto& e : entries) {
    if (!by_file.count(e.run.file)) order.push_back(e.run.file);
    by_file[e.run.file].push_back(&e);
  }
  nlohmann::json out = {{"quick", quick}, {"scenarios", nlohmann::json::array()}};
  for (const auto& file : order) {
    const auto& runs = by_file[file];
    nlohmann::json s = {{"file", file}, {"runs", runs.size()}, {"seeds", nlohmann::json::array()}};
    int passed = 0, invalid = 0, errors = 0;
    std::vector<std::string> check_order, fig_order;
    std::map<std::string, std::vector<double>> checks, figs;
    std::map<std::string, int> check_passes;
    for (const SeededEntry* e : runs) {
      s["seeds"].push_back(e->seed);
      const nlohmann::json& r = e->run.results;
      if (!r.is_object()) {
        ++errors;
        continue;
      }
      s["scenario"] = r.value("scenario", file);
      s["gating"] = r.value("gating", true);
      passed += r.value("passed", false) ? 1 : 0;
      invalid += invalidRun(e->run);
      for (const auto& c : r["checks"]) {
        const std::string name = c["name"].get<std::string>();
        if (!checks.count(name)) check_order.push_back(name);
        checks[name].push_back(c["value"].is_number() ? c["value"].get<double>() : std::nan(""));
        check_passes[name] += c["passed"].get<bool>() ? 1 : 0;
      }
      for (const auto& [name, v] : figures(r)) {
        if (!figs.count(name)) fig_order.push_back(name);
        figs[name].push_back(v);
      }
    }
    s["passed"] = passed;
    s["invalid"] = invalid;
    s["errors"] = errors;
    s["pass_rate"] = runs.empty() ? 0.0 : double(passed) / runs.size();
    const auto stat = [](const Spread& sp) {
      return nlohmann::json{{"mean", sp.mean}, {"std", sp.std}, {"min", sp.min}, {"max", sp.max}, {"count", sp.count}};
    };
    for (const auto& name : check_order) {
      nlohmann::json c = stat(spreadOf(checks[name]));
      c["name"] = name;
      c["passes"] = check_passes[name];
      s["checks"].push_back(c);
    }
    for (const auto& name : fig_order) {
      nlohmann::json f = stat(spreadOf(figs[name]));
      f["name"] = name;
      s["figures"].push_back(f);
    }
    out["scenarios"].push_back(s);
  }
  return out;
}

void writeMonteCarloSummary(const std::string& out_dir, const std::vector<SeededEntry>& entries, bool quick,
                            const std::string& command) {
  const nlohmann::json j = monteCarloJson(entries, quick);
  std::ostringstream o;
  o << "# Monte-Carlo summary (" << (quick ? "quick" : "full-size") << " runs)\n\n"
    << "Reproduce: `" << command << "`. A check's value is mean ± std over the seeds whose run measured "
       "it; `passes` counts the seeds on which it held. An invalid run (the world did not do what the "
       "file declares) is counted apart and is not a pass.\n\n"
    << "| scenario | gating | seeds | passed | invalid | ATE posyaw [m] | ATE se3 [m] | coverage | "
       "detection recall: frames / events |\n"
    << "|---|---|---|---|---|---|---|---|---|\n";
  const auto fig = [](const nlohmann::json& s, const std::string& name) {
    for (const auto& f : s.value("figures", nlohmann::json::array()))
      if (f["name"] == name && f["count"].get<int>() > 0)
        return fmt::format("{:.4g} ± {:.2g}", f["mean"].get<double>(), f["std"].get<double>());
    return std::string("—");
  };
  const auto detections = [&](const nlohmann::json& s) {  // "key: frames / events" per detection
    std::string out;
    for (const auto& f : s.value("figures", nlohmann::json::array())) {
      const std::string name = f["name"].get<std::string>();
      const std::string tag = " recall (frames)";
      if (name.size() <= tag.size() || name.compare(name.size() - tag.size(), tag.size(), tag) != 0) continue;
      const std::string key = name.substr(0, name.size() - tag.size());
      out += (out.empty() ? "" : "; ") + key + ": " + fig(s, name) + " / " + fig(s, key + " recall (events)");
    }
    return out.empty() ? std::string("—") : out;
  };
  for (const auto& s : j["scenarios"])
    o << "| " << s.value("scenario", s["file"].get<std::string>()) << " | " << (s.value("gating", true) ? "yes" : "no")
      << " | " << s["runs"] << " | " << s["passed"] << " | " << s["invalid"] << " | " << fig(s, "ATE posyaw [m]")
      << " | " << fig(s, "ATE se3 [m]") << " | " << fig(s, "coverage") << " | " << detections(s) << " |\n";
  for (const auto& s : j["scenarios"]) {
    o << "\n## " << s.value("scenario", s["file"].get<std::string>()) << "\n\nSeeds " << s["seeds"].dump()
      << "; passed " << s["passed"] << " of " << s["runs"] << ", invalid " << s["invalid"] << ", errors "
      << s["errors"] << ".\n\n| check or figure | mean ± std | min | max | passes |\n|---|---|---|---|---|\n";
    const auto row = [&](const nlohmann::json& c, const std::string& passes) {
      if (c["count"].get<int>() == 0) {
        // A word (init.mode) or null on every seed: no spread; its passes still count.
        o << "| " << c["name"].get<std::string>() << " | no number | — | — | " << passes << " |\n";
        return;
      }
      o << fmt::format("| {} | {:.4g} ± {:.2g} | {:.4g} | {:.4g} | {} |\n", c["name"].get<std::string>(),
                       c["mean"].get<double>(), c["std"].get<double>(), c["min"].get<double>(),
                       c["max"].get<double>(), passes);
    };
    for (const auto& c : s.value("checks", nlohmann::json::array()))
      row(c, fmt::format("{} of {}", c["passes"].get<int>(), s["runs"].get<int>()));
    for (const auto& f : s.value("figures", nlohmann::json::array())) row(f, "");
  }
  writeFileAtomically(out_dir + "/montecarlo.json", [&](std::ostream& f) { f << j.dump(2) << "\n"; });
  writeFileAtomically(out_dir + "/montecarlo.md", [&](std::ostream& f) { f << o.str(); });
}

}  // namespace gf
