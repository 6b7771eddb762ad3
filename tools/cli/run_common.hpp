// Options and printing shared by run, replay and record.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "scenarios/core/scenario.hpp"
#include "scenarios/run/runner.hpp"

namespace gf::cli {

struct ScenarioArgs {
  std::string scenario;
  std::string out;
  std::vector<std::string> sets;
  int seed = -1;
  bool quick = false;
  bool quiet = false;
  bool no_baselines = false;
  bool require_all = false;
};

/// Adds --out, --seed, --quick, --set, --quiet, --no-baselines, --require-all.
void addScenarioOptions(CLI::App* cmd, ScenarioArgs& a);
/// Loads the scenario with --quick/--seed/--set applied.
Scenario loadFromArgs(const ScenarioArgs& a);
/// Default run folder: runs/<name>[-quick].
std::string outDir(const ScenarioArgs& a, const Scenario& s);
/// Prints the check table; returns the exit code (0 every measured check passed, 1 a check
/// failed or, with --require-all, was not measured, 2 the run is invalid: its problems go to
/// stderr).
int printOutcome(const RunOutput& out, const std::string& dir);

}  // namespace gf::cli
