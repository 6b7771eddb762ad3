#include "scenarios/report/sweep_summary.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "estimator/io/atomic_file.hpp"
#include "estimator/io/strict_yaml.hpp"

namespace gf {
namespace {

std::string comboName(const std::vector<std::pair<std::string, std::string>>& params) {
  std::string s;
  for (const auto& [k, v] : params) s += (s.empty() ? "" : " ") + k + "=" + v;
  return s.empty() ? "(default)" : s;
}

double numberOr(const nlohmann::json& r, const char* section, const char* key) {
  if (!r.is_object() || !r.contains(section) || !r[section].contains(key) || !r[section][key].is_number())
    return std::nan("");
  return r[section][key].get<double>();
}

}  // namespace

std::vector<std::vector<std::pair<std::string, std::string>>> expandGrid(const std::vector<std::string>& specs) {
  std::vector<std::vector<std::pair<std::string, std::string>>> grid{{}};
  for (const auto& spec : specs) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
      throw InputError("--param '" + spec + "': expected key.path=v1,v2,...");
    std::vector<std::string> values;
    std::stringstream ss(spec.substr(eq + 1));
    for (std::string v; std::getline(ss, v, ',');) {
      if (v.empty()) throw InputError("--param '" + spec + "': empty value");
      values.push_back(v);
    }
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& combo : grid)
      for (const auto& v : values) {
        auto c = combo;
        c.emplace_back(spec.substr(0, eq), v);
        next.push_back(c);
      }
    grid = next;
  }
  return grid;
}

void writeSweepSummary(const std::string& out_dir, const std::vector<SweepRun>& runs) {
  std::ostringstream csv;
  csv << "combination,seed,exit_code,passed,ate_rmse_m,init_time_s,frame_ms_p50\n";
  std::map<std::string, std::vector<const SweepRun*>> by_combo;
  nlohmann::json j = nlohmann::json::array();
  for (const auto& r : runs) {
    const std::string name = comboName(r.params);
    by_combo[name].push_back(&r);
    const bool passed = r.results.is_object() && r.results.value("passed", false);
    csv << "\"" << name << "\"," << r.seed << "," << r.exit_code << "," << (passed ? 1 : 0) << ","
        << numberOr(r.results, "metrics", "ate_rmse_m") << "," << numberOr(r.results, "metrics", "init_time_s")
        << "," << numberOr(r.results, "timing", "frame_ms_p50") << "\n";
    j.push_back({{"combination", name}, {"seed", r.seed}, {"exit_code", r.exit_code}, {"results", r.results}});
  }
  std::ostringstream md;
  md << "# Sweep summary\n\n" << runs.size() << " runs.\n\n"
     << "| combination | runs | pass rate | ATE mean [m] | ATE std [m] | ATE max [m] |\n|---|---|---|---|---|---|\n";
  for (const auto& [name, list] : by_combo) {
    int pass = 0, n = 0;
    double sum = 0, sum2 = 0, mx = 0;
    for (const auto* r : list) {
      pass += (r->results.is_object() && r->results.value("passed", false)) ? 1 : 0;
      const double a = numberOr(r->results, "metrics", "ate_rmse_m");
      if (std::isnan(a)) continue;
      ++n; sum += a; sum2 += a * a; mx = std::max(mx, a);
    }
    const double mean = n ? sum / n : std::nan(""), sd = n ? std::sqrt(std::max(0.0, sum2 / n - mean * mean)) : std::nan("");
    md << fmt::format("| {} | {} | {:.0f} % | {:.4f} | {:.4f} | {:.4f} |\n", name, list.size(),
                      100.0 * pass / double(list.size()), mean, sd, mx);
  }
  writeFileAtomically(out_dir + "/sweep.csv", [&](std::ostream& o) { o << csv.str(); });
  writeFileAtomically(out_dir + "/sweep.json", [&](std::ostream& o) { o << j.dump(2) << "\n"; });
  writeFileAtomically(out_dir + "/sweep.md", [&](std::ostream& o) { o << md.str(); });
}

}  // namespace gf
