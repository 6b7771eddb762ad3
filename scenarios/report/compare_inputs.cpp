#include "scenarios/report/compare_inputs.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "estimator/io/strict_yaml.hpp"
#include "scenarios/report/json_path.hpp"

namespace gf {
namespace fs = std::filesystem;
namespace {

/// N of a folder named "seed<N>" (a trailing '/' allowed), kNoSeed otherwise.
int seedOfRunDir(std::string dir) {
  while (!dir.empty() && dir.back() == '/') dir.pop_back();
  const std::string name = fs::path(dir).filename().string();
  if (name.size() <= 4 || name.compare(0, 4, "seed") != 0 || name.size() > 13) return kNoSeed;
  const std::string digits = name.substr(4);
  if (digits.find_first_not_of("0123456789") != std::string::npos) return kNoSeed;
  return std::stoi(digits);
}

nlohmann::json parseFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
}

std::vector<CompareRun> fromSweep(const std::string& path) {
  const nlohmann::json j = parseFile(path);
  if (!j.is_array()) throw InputError(path + ": expected a list of runs");
  std::string scenario = "sweep";
  std::set<std::size_t> combos;
  for (const auto& e : j) {
    if (const auto* s = jsonAt(e, {"results", "scenario"}); s && s->is_string()) scenario = s->get<std::string>();
    if (const auto* c = jsonAt(e, {"combo_index"}); c && c->is_number_unsigned()) combos.insert(c->get<std::size_t>());
  }
  std::vector<CompareRun> out;
  for (std::size_t k = 0; k < j.size(); ++k) {
    const auto& e = j[k];
    const std::string where = path + ": run " + std::to_string(k);
    const auto* seed = jsonAt(e, {"seed"});
    const auto* combo = jsonAt(e, {"combo_index"});
    if (!seed || !seed->is_number_integer() || !combo || !combo->is_number_unsigned())
      throw InputError(where + ": expected seed and combo_index");
    CompareRun r;
    r.group = scenario + "#" + std::to_string(combo->get<std::size_t>());
    r.label = combos.size() > 1 ? scenario + " " + e.value("combination", "") : scenario;
    r.seed = seed->get<int>();
    r.exit_code = e.value("exit_code", 0);
    r.results = e.value("results", nlohmann::json());
    out.push_back(r);
  }
  return out;
}

std::vector<CompareRun> fromSuite(const std::string& path) {
  const nlohmann::json j = parseFile(path);
  const auto* runs = jsonAt(j, {"runs"});
  if (!runs || !runs->is_array()) throw InputError(path + ": expected an object with a list 'runs'");
  std::vector<CompareRun> out;
  for (std::size_t k = 0; k < runs->size(); ++k) {
    const auto& e = (*runs)[k];
    const std::string where = path + ": runs[" + std::to_string(k) + "]";
    if (!e.is_object() || !e.contains("file") || !e["file"].is_string()) throw InputError(where + ": expected 'file'");
    CompareRun r;
    r.exit_code = e.value("exit_code", 0);
    r.results = e.value("results", nlohmann::json());
    const std::string stem = fs::path(e["file"].get<std::string>()).stem().string();
    r.group = r.label = r.results.is_object() ? r.results.value("scenario", stem) : stem;
    // A run without results.json: its seed from a Monte-Carlo run folder's name (".../seed<N>").
    if (const auto* s = jsonAt(r.results, {"seed"}); s && s->is_number_integer()) r.seed = s->get<int>();
    else r.seed = seedOfRunDir(e.value("run_dir", ""));
    out.push_back(r);
  }
  return out;
}

}  // namespace

std::vector<CompareRun> readCompareRuns(const std::string& dir) {
  if (fs::is_regular_file(dir + "/summary.json")) return fromSuite(dir + "/summary.json");
  if (fs::is_regular_file(dir + "/sweep.json")) return fromSweep(dir + "/sweep.json");
  throw InputError(dir + ": neither summary.json (a suite's output) nor sweep.json (a sweep's, or `sweep merge`'s)");
}

std::vector<ComparedFigure> comparedFigures(const nlohmann::json& r) {
  std::vector<ComparedFigure> out;
  std::set<std::string> checked;
  if (const auto* checks = jsonAt(r, {"checks"}); checks && checks->is_array())
    for (const auto& c : *checks) {
      const std::string better = c.value("better", "");
      checked.insert(c.value("name", ""));
      if (better.empty()) continue;
      double v = jsonNumber(jsonAt(c, {"value"}));
      // Measured and failed without a value (a detector that never fired has no latency): the
      // worst value there is, so the pair ranks as the largest change rather than dropping out.
      if (std::isnan(v) && c.value("status", "") == "failed")
        v = better == "lower" ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
      out.push_back({c.value("name", "?"), v, better, true});
    }
  struct Extra {
    const char* name;
    double value;
    const char* same_as_check;
  };
  const Extra extra[] = {
      {"ATE [m]", jsonNumber(jsonAt(r, {"metrics", "ate_rmse_m"})), "accuracy.ate_rmse_m"},
      {"ATE se3 [m]", jsonNumber(jsonAt(r, {"metrics", "ate_by_alignment", "se3", "ate_rmse_m"})), ""},
      {"rotation ATE [deg]", jsonNumber(jsonAt(r, {"metrics", "ate_rot_rmse_deg"})), ""},
      {"RPE 1 s [m]", jsonNumber(jsonAt(r, {"metrics", "rpe_1s_m"})), ""},
      {"vertical drift, absolute [m]", std::fabs(jsonNumber(jsonAt(r, {"metrics", "drift_z_m"}))), ""},
      {"init time [s]", jsonNumber(jsonAt(r, {"metrics", "init_time_s"})), "init.time_s"}};
  for (const auto& e : extra)
    if (!*e.same_as_check || !checked.count(e.same_as_check)) out.push_back({e.name, e.value, "lower", false});
  return out;
}

bool comparedRunPassed(const CompareRun& r) {
  return r.exit_code == 0 && r.results.is_object() && r.results.value("passed", false);
}

}  // namespace gf
