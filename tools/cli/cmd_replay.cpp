// groundfusion replay: the estimator and the checks on a recorded dataset.
#include "scenarios/run/runner.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/run_common.hpp"

namespace gf::cli {
namespace {

void setupReplay(CLI::App& app, int& rc) {
  auto args = std::make_shared<ScenarioArgs>();
  auto dataset = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("replay", "Run the estimator and checks on a recorded dataset");
  cmd->add_option("dataset", *dataset, "Dataset folder (from record)")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--scenario", args->scenario, "Scenario YAML (estimator config and checks)")
      ->required()->check(CLI::ExistingFile);
  addScenarioOptions(cmd, *args);
  auto map = std::make_shared<bool>(false);
  cmd->add_flag("--map", *map,
                "Build the dense colour map from the dataset's RGB-D (map.ply; graded against the scenario's "
                "world when the dataset's ground truth fits it, else against the ground-truth-poses map)");
  cmd->callback([args, dataset, map, &rc] {
    const Scenario s = loadFromArgs(*args);
    auto source = makeDatasetSource(*dataset);
    RunOptions opts;
    opts.out_dir = args->out.empty() ? outDir(*args, s) + "-replay" : args->out;
    opts.progress = !args->quiet;
    opts.baselines = !args->no_baselines;
    opts.require_all = args->require_all;
    opts.map = *map;
    rc = printOutcome(runScenario(s, *source, opts), opts.out_dir);
  });
}

}  // namespace
}  // namespace gf::cli

GF_REGISTER_COMMAND(replay, gf::cli::setupReplay);
