// groundfusion record: render once, write a dataset folder.
#include <iostream>

#include "scenarios/run/map_eval_record.hpp"
#include "scenarios/run/runner.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/run_common.hpp"

namespace gf::cli {
namespace {

void setupRecord(CLI::App& app, int& rc) {
  auto args = std::make_shared<ScenarioArgs>();
  CLI::App* cmd = app.add_subcommand("record", "Simulate a scenario and write its dataset");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "Dataset folder")->required();
  cmd->add_option("--seed", args->seed, "Override the scenario seed")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quick", args->quick, "Use the scenario's quick (CI) variant");
  cmd->add_option("--set", args->sets, "Override any scenario key: key.path=value");
  cmd->add_flag("--quiet", args->quiet, "No progress bar");
  auto segment = std::make_shared<bool>(false);
  cmd->add_flag("--segment", *segment, "Also write moving-object masks (segment/<t_ns>.png)");
  auto png = std::make_shared<int>(0);
  cmd->add_option("--png-compression", *png,
                  "PNG zlib level of the images, 0 (fastest to write and read, ~1.5 MB a 640x480 frame) .. 9 "
                  "(smallest); lossless at any level")
      ->check(CLI::Range(0, 9));
  auto map = std::make_shared<bool>(false);
  cmd->add_flag("--map", *map,
                "Also fuse the dataset's RGB-D at ground-truth poses: map_gt_poses.ply, occupancy.pgm, "
                "map.json (accuracy vs the true geometry)");
  cmd->callback([args, segment, png, map, &rc] {
    const Scenario s = loadFromArgs(*args);
    auto source = makeSimSource(s.sim);
    recordDataset(s, *source, args->out, !args->quiet, *segment, *png);
    std::cout << "dataset written to " << args->out << "\n";
    if (*map) {
      const auto j = buildDatasetMap(s, args->out);
      const auto& g = j["ground_truth_poses"];
      std::cout << "map (ground-truth poses): " << g["points"] << " points, accuracy mean "
                << g["accuracy_mean_m"] << " m, completeness " << g["completeness"] << ", ghosts "
                << g["ghost_share"] << " -> " << args->out << "/map_gt_poses.ply\n";
    }
    rc = 0;
  });
}

}  // namespace
}  // namespace gf::cli

GF_REGISTER_COMMAND(record, gf::cli::setupRecord);
