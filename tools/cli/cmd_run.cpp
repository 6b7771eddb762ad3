// groundfusion run: sim -> estimator -> checks in one process.
#include "scenarios/core/scenario.hpp"
#include "scenarios/run/runner.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/run_common.hpp"

namespace gf::cli {
namespace {

void setupRun(CLI::App& app, int& rc) {
  auto args = std::make_shared<ScenarioArgs>();
  auto record = std::make_shared<std::string>();
  auto map = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("run", "Run a scenario: simulate, estimate, check");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required()->check(CLI::ExistingFile);
  addScenarioOptions(cmd, *args);
  cmd->add_option("--record", *record, "Also write the dataset to this folder");
  cmd->add_flag("--map", *map, "Build the dense colour map (map.ply, accuracy vs the true geometry)");
  cmd->callback([args, record, map, &rc] {
    const Scenario s = loadFromArgs(*args);
    auto source = makeSimSource(s.sim);
    RunOptions opts;
    opts.out_dir = outDir(*args, s);
    opts.record_dir = *record;
    opts.map = *map;
    opts.progress = !args->quiet;
    opts.baselines = !args->no_baselines;
    opts.require_all = args->require_all;
    rc = printOutcome(runScenario(s, *source, opts), opts.out_dir);
  });
}

}  // namespace
}  // namespace gf::cli

GF_REGISTER_COMMAND(run, gf::cli::setupRun);
