// groundfusion sweep: a scenario over a parameter grid and N seeds (fault-injection studies,
// Monte-Carlo), in parallel processes; sweep.csv, sweep.json, sweep.md, curves.
//   sweep S.yaml --set faults[0].speed=0.05:0.05:0.25 --seeds 5 --jobs 2 --out DIR
//   sweep S.yaml ... --shard 0/2 --out DIR0   (one slice, for batch schedulers)
//   sweep merge DIR0 DIR1 --out DIR           (the same summary as one unsharded sweep)
#include <filesystem>
#include <iostream>

#include "estimator/io/strict_yaml.hpp"
#include "scenarios/core/scenario.hpp"
#include "scenarios/report/suite_summary.hpp"
#include "scenarios/report/sweep_summary.hpp"
#include "tools/cli/child_runs.hpp"
#include "tools/cli/commands.hpp"

namespace gf::cli {
namespace fs = std::filesystem;
namespace {

struct SweepArgs {
  std::string scenario;
  std::vector<std::string> params;
  int seeds = 1;
  int jobs = 1;
  std::string out = "runs/sweep";
  std::string shard = "0/1";
  bool quick = false;
  std::vector<std::string> merge_dirs;
};

struct Planned {
  ChildRun child;
  SweepRun run;
};

/// Every (combination, seed) run of the full grid, in grid order.
std::vector<Planned> plan(const SweepArgs& a, std::uint64_t base_seed, const std::vector<SweepCombo>& grid) {
  std::vector<Planned> all;
  for (std::size_t c = 0; c < grid.size(); ++c)
    for (int k = 0; k < a.seeds; ++k) {
      const int seed = int(base_seed) + k;
      const std::string dir = a.out + "/c" + std::to_string(c) + "_s" + std::to_string(seed);
      ChildRun r{{"run", a.scenario, "--quiet", "--out", dir, "--seed", std::to_string(seed)}, dir + ".log"};
      if (a.quick) r.args.push_back("--quick");
      for (const auto& [key, v] : grid[c]) { r.args.push_back("--set"); r.args.push_back(key + "=" + v); }
      all.push_back({r, {grid[c], seed, 0, nullptr, c}});
    }
  return all;
}

int runSweep(const SweepArgs& a) {
  if (a.scenario.empty()) throw InputError("sweep: a scenario file is required (or `sweep merge DIRS`)");
  if (!fs::is_regular_file(a.scenario)) throw InputError("sweep: " + a.scenario + ": no such file");
  const auto [shard_i, shard_n] = parseShard(a.shard);
  const Scenario base = loadScenario(a.scenario, a.quick);  // validates the file up front
  const auto grid = expandGrid(a.params);
  for (const auto& combo : grid) {  // every combination must load before anything runs
    std::vector<std::string> sets;
    for (const auto& [k, v] : combo) sets.push_back(k + "=" + v);
    loadScenario(a.scenario, a.quick, sets);
  }
  const auto all = plan(a, base.sim.seed, grid);
  std::vector<ChildRun> children;
  std::vector<SweepRun> runs;
  for (std::size_t i : shardIndices(all.size(), shard_i, shard_n)) {
    children.push_back(all[i].child);
    runs.push_back(all[i].run);
  }
  fs::create_directories(a.out);
  runChildren(children, a.jobs, [&](std::size_t i, int code) {
    runs[i].exit_code = code;
    runs[i].results = loadSuiteEntry(a.scenario, children[i].args[4], code).results;
    std::cout << "  " << (code == 0 ? "pass" : code == 1 ? "FAIL" : "ERROR") << "  " << children[i].args[4] << "\n";
  });
  writeSweepSummary(a.out, runs);
  std::cout << "sweep: " << runs.size() << " of " << all.size() << " runs (shard " << a.shard << "); summary in "
            << a.out << "/sweep.md\n";
  for (const auto& r : runs)
    if (r.exit_code >= 2) return 2;
  return 0;
}

int runMerge(const SweepArgs& a) {
  std::vector<std::vector<SweepRun>> shards;
  for (const auto& d : a.merge_dirs) shards.push_back(readSweepRuns(d));
  const auto runs = mergeSweepRuns(shards);
  fs::create_directories(a.out);
  writeSweepSummary(a.out, runs);
  std::cout << "sweep merge: " << runs.size() << " runs from " << shards.size() << " folders; summary in " << a.out
            << "/sweep.md\n";
  return 0;
}

void setupSweep(CLI::App& app, int& rc) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", "Run a scenario over a parameter grid and several seeds");
  cmd->add_option("scenario", a->scenario, "Scenario YAML");
  cmd->add_option("--set,--param", a->params,
                  "key.path=v1,v2,... or key.path=start:step:stop (repeatable; cartesian product)");
  cmd->add_option("--seeds", a->seeds, "Seeds per combination (scenario seed, +1, ...)")->check(CLI::Range(1, 10000));
  cmd->add_option("--jobs,-j", a->jobs, "Parallel processes")->check(CLI::Range(1, 64));
  cmd->add_option("--out", a->out, "Output folder");
  cmd->add_option("--shard", a->shard, "Run slice i of N of the run list (i/N, 0-based), then `sweep merge`");
  cmd->add_flag("--quick", a->quick, "Quick variant");
  CLI::App* merge = cmd->add_subcommand("merge", "Combine the folders of sharded sweeps into one summary");
  merge->add_option("dirs", a->merge_dirs, "Sweep output folders")->required()->check(CLI::ExistingDirectory);
  merge->add_option("--out", a->out, "Output folder")->required();
  merge->callback([a, &rc] { rc = runMerge(*a); });
  cmd->callback([a, cmd, merge, &rc] {
    if (merge->parsed()) return;
    (void)cmd;
    rc = runSweep(*a);
  });
}

}  // namespace
}  // namespace gf::cli

GF_REGISTER_COMMAND(sweep, gf::cli::setupSweep);
