#include "scenarios/report/sweep_plan.hpp"

#include <filesystem>
#include <fstream>
#include <set>

#include <fmt/format.h>

#include "estimator/io/atomic_file.hpp"
#include "estimator/io/strict_yaml.hpp"
#include "scenarios/report/suite_summary.hpp"

namespace gf {
namespace fs = std::filesystem;
namespace {

nlohmann::json comboJson(const SweepCombo& c) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& [k, v] : c) j.push_back({k, v});
  return j;
}

/// The study without its slice, for comparing two folders' plans.
nlohmann::json studyJson(const SweepPlan& p) {
  nlohmann::json j = p.toJson();
  j.erase("shard");
  return j;
}

template <class T>
T field(const nlohmann::json& j, const char* key, const std::string& at) {
  if (!j.is_object() || !j.contains(key)) throw InputError(at + ": missing field '" + key + "'");
  try {
    return j[key].get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(at + ": field '" + key + "' has the wrong type");
  }
}

SweepPlan planFromJson(const nlohmann::json& j, const std::string& at) {
  SweepPlan p;
  p.scenario = field<std::string>(j, "scenario", at);
  p.quick = field<bool>(j, "quick", at);
  p.specs = field<std::vector<std::string>>(j, "set", at);
  p.first_seed = field<int>(j, "first_seed", at);
  p.seeds = field<int>(j, "seeds", at);
  p.shard = field<int>(j, "shard", at);
  p.shards = field<int>(j, "shards", at);
  if (p.shards < 1 || p.shard < 0 || p.shard >= p.shards) throw InputError(at + ": shard must be 0 <= shard < shards");
  const auto runs = field<nlohmann::json>(j, "runs", at);
  if (!runs.is_array()) throw InputError(at + ": field 'runs' must be a list");
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const std::string rat = at + ": runs[" + std::to_string(k) + "]";
    PlannedRun r;
    r.name = field<std::string>(runs[k], "name", rat);
    r.combo_index = field<std::size_t>(runs[k], "combo_index", rat);
    r.seed = field<int>(runs[k], "seed", rat);
    for (const auto& kv : field<nlohmann::json>(runs[k], "params", rat)) {
      if (!kv.is_array() || kv.size() != 2 || !kv[0].is_string() || !kv[1].is_string())
        throw InputError(rat + ": params entries must be [key, value] strings");
      r.params.emplace_back(kv[0].get<std::string>(), kv[1].get<std::string>());
    }
    p.runs.push_back(r);
  }
  return p;
}

/// A planned run's finished results from its folder, or nullopt when it has none complete.
std::optional<SweepRun> finishedRun(const std::string& dir, const PlannedRun& pr) {
  const SuiteEntry e = loadSuiteEntry("", dir + "/" + pr.name, 0);
  const int code = finishedExitCode(e.results);
  if (code < 0 || e.results.value("seed", -1) != pr.seed) return std::nullopt;
  return SweepRun{pr.params, pr.seed, code, e.results, pr.combo_index};
}

}  // namespace

nlohmann::json SweepPlan::toJson() const {
  nlohmann::json rs = nlohmann::json::array();
  for (const auto& r : runs)
    rs.push_back({{"name", r.name}, {"combo_index", r.combo_index}, {"seed", r.seed}, {"params", comboJson(r.params)}});
  return {{"scenario", scenario}, {"quick", quick}, {"set", specs}, {"first_seed", first_seed},
          {"seeds", seeds},       {"shard", shard}, {"shards", shards}, {"runs", rs}};
}

bool SweepPlan::sameStudy(const SweepPlan& o) const { return studyJson(*this) == studyJson(o); }

SweepPlan makeSweepPlan(const std::string& scenario, bool quick, const std::vector<std::string>& specs,
                        int first_seed, int seeds, int shard, int shards) {
  SweepPlan p{scenario, quick, specs, first_seed, seeds, shard, shards, {}};
  const auto grid = expandGrid(specs);
  for (std::size_t c = 0; c < grid.size(); ++c)
    for (int k = 0; k < seeds; ++k) {
      const int seed = first_seed + k;
      p.runs.push_back({"c" + std::to_string(c) + "_s" + std::to_string(seed), grid[c], c, seed});
    }
  return p;
}

std::optional<SweepPlan> readSweepPlan(const std::string& dir) {
  const std::string path = dir + "/sweep_plan.json";
  std::ifstream in(path);
  if (!in) return std::nullopt;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  return planFromJson(j, path);
}

void writeSweepPlan(const std::string& dir, const SweepPlan& plan) {
  writeFileAtomically(dir + "/sweep_plan.json", [&](std::ostream& o) { o << plan.toJson().dump(2) << "\n"; });
}

MergedSweep mergeSweepFolders(const std::vector<std::string>& dirs) {
  std::optional<SweepPlan> study;
  std::string study_dir;
  std::vector<std::vector<SweepRun>> found;
  std::set<int> slices;
  for (const auto& dir : dirs) {
    if (!fs::is_directory(dir)) continue;  // a shard that never started: its runs are missing
    const auto plan = readSweepPlan(dir);
    if (!plan) {
      found.push_back(readSweepRuns(dir));
      continue;
    }
    if (!study) {
      study = plan;
      study_dir = dir;
    } else if (!plan->sameStudy(*study)) {
      throw InputError("sweep merge: " + dir + "/sweep_plan.json and " + study_dir +
                       "/sweep_plan.json describe different studies (scenario, --set, seeds or shard count)");
    }
    if (!slices.insert(plan->shard).second)
      throw InputError(fmt::format("sweep merge: shard {}/{} appears in two folders ({})", plan->shard, plan->shards, dir));
    std::vector<SweepRun> runs;
    for (std::size_t i : plan->mine())
      if (auto r = finishedRun(dir, plan->runs[i])) runs.push_back(*r);
    found.push_back(runs);
  }
  MergedSweep out;
  out.runs = mergeSweepRuns(found);
  if (study) {
    std::set<std::pair<std::size_t, int>> have;
    for (const auto& r : out.runs) have.insert({r.combo_index, r.seed});
    for (const auto& pr : study->runs)
      if (!have.count({pr.combo_index, pr.seed})) out.missing.push_back(pr);
  }
  return out;
}

}  // namespace gf
