#include "tools/cli/run_common.hpp"

#include <iostream>

#include <fmt/format.h>

#include "scenarios/report/report.hpp"

namespace gf::cli {

void addScenarioOptions(CLI::App* cmd, ScenarioArgs& a) {
  cmd->add_option("--out", a.out, "Run folder (default runs/<name>)");
  cmd->add_option("--seed", a.seed, "Override the scenario seed")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quick", a.quick, "Use the scenario's quick (CI) variant");
  cmd->add_option("--set", a.sets, "Override any scenario key: key.path=value (repeatable)");
  cmd->add_flag("--quiet", a.quiet, "No progress bar");
  cmd->add_flag("--no-baselines", a.no_baselines, "Do not run the baselines");
  cmd->add_flag("--require-all", a.require_all,
                "A check that cannot be measured (no truth, labels, masks or baseline) fails the run (CI)");
}

Scenario loadFromArgs(const ScenarioArgs& a) {
  std::vector<std::string> sets = a.sets;
  if (a.seed >= 0) sets.push_back("seed=" + std::to_string(a.seed));
  return loadScenario(a.scenario, a.quick, sets);
}

std::string outDir(const ScenarioArgs& a, const Scenario& s) {
  return a.out.empty() ? "runs/" + s.name + (s.quick ? "-quick" : "") : a.out;
}

int printOutcome(const RunOutput& out, const std::string& dir) {
  const auto& r = out.results;
  const int not_measured = r.value("not_measured", 0);
  std::cout << fmt::format("scenario {}  seed {}  -> {}{}\n", r.value("scenario", ""), r.value("seed", 0),
                           out.invalid ? "INVALID" : out.passed ? "PASSED" : "FAILED",
                           not_measured == 0 ? ""
                           : fmt::format(" ({} check{} not measured{})", not_measured, not_measured == 1 ? "" : "s",
                                         r.value("require_all", false) ? ", --require-all" : ""));
  if (out.invalid) {
    std::cerr << "error: the run is invalid: the world did not do what the scenario declares "
                 "(`groundfusion check` finds this without the estimator):\n";
    for (const auto& p : r["validity"]["problems"]) std::cerr << "  " << p.get<std::string>() << "\n";
  }
  for (const auto& c : r["checks"])
    std::cout << fmt::format("  [{}] {:<28} {}\n",
                             checkStatus(c) == "not_measured" ? "n/m " : c["passed"].get<bool>() ? "pass" : "FAIL",
                             c["name"].get<std::string>(), c["detail"].get<std::string>());
  std::cout << "results: " << dir << "/results.json, report: " << dir << "/report.md\n";
  return out.invalid ? 2 : out.passed ? 0 : 1;
}

}  // namespace gf::cli
