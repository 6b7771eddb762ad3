// groundfusion sweep: a scenario over a parameter grid and N seeds (fault-injection studies,
// Monte-Carlo), in parallel processes; sweep.csv, sweep.json, sweep.md.
#include <filesystem>
#include <fstream>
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
  bool quick = false;
};

int runSweep(const SweepArgs& a) {
  const Scenario base = loadScenario(a.scenario, a.quick);  // validates the file up front
  const auto grid = expandGrid(a.params);
  for (const auto& combo : grid) {  // every combination must load before anything runs
    std::vector<std::string> sets;
    for (const auto& [k, v] : combo) sets.push_back(k + "=" + v);
    loadScenario(a.scenario, a.quick, sets);
  }
  fs::create_directories(a.out);
  std::vector<ChildRun> children;
  std::vector<SweepRun> runs;
  for (std::size_t c = 0; c < grid.size(); ++c)
    for (int k = 0; k < a.seeds; ++k) {
      const int seed = int(base.sim.seed) + k;
      const std::string dir = a.out + "/c" + std::to_string(c) + "_s" + std::to_string(seed);
      ChildRun r{{"run", a.scenario, "--quiet", "--out", dir, "--seed", std::to_string(seed)}, dir + ".log"};
      if (a.quick) r.args.push_back("--quick");
      for (const auto& [key, v] : grid[c]) { r.args.push_back("--set"); r.args.push_back(key + "=" + v); }
      children.push_back(r);
      runs.push_back({grid[c], seed, 0, nullptr});
    }
  runChildren(children, a.jobs, [&](std::size_t i, int code) {
    runs[i].exit_code = code;
    runs[i].results = loadSuiteEntry(a.scenario, children[i].args[4], code).results;
    std::cout << "  " << (code == 0 ? "pass" : code == 1 ? "FAIL" : "ERROR") << "  " << children[i].args[4] << "\n";
  });
  writeSweepSummary(a.out, runs);
  std::cout << "sweep: " << runs.size() << " runs; summary in " << a.out << "/sweep.md\n";
  for (const auto& r : runs)
    if (r.exit_code >= 2) return 2;
  return 0;
}

void setupSweep(CLI::App& app, int& rc) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", "Run a scenario over a parameter grid and several seeds");
  cmd->add_option("scenario", a->scenario, "Scenario YAML")->required()->check(CLI::ExistingFile);
  cmd->add_option("--param", a->params, "key.path=v1,v2,... (repeatable; cartesian product)");
  cmd->add_option("--seeds", a->seeds, "Seeds per combination (scenario seed, +1, ...)")->check(CLI::Range(1, 10000));
  cmd->add_option("--jobs,-j", a->jobs, "Parallel processes")->check(CLI::Range(1, 64));
  cmd->add_option("--out", a->out, "Output folder");
  cmd->add_flag("--quick", a->quick, "Quick variant");
  cmd->callback([a, &rc] { rc = runSweep(*a); });
}

}  // namespace
}  // namespace gf::cli

GF_REGISTER_COMMAND(sweep, gf::cli::setupSweep);
