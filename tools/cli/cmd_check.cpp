// groundfusion check: the scenario's physics only (no rendering, no GNSS, no estimator), to
// tell in seconds whether the world does what the file declares (scenarios/run/validity.hpp).
#include <iostream>

#include <fmt/format.h>

#include "scenarios/run/validity.hpp"
#include "sim/simulator.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/run_common.hpp"

namespace gf::cli {
namespace {

void setupCheck(CLI::App& app, int& rc) {
  auto args = std::make_shared<ScenarioArgs>();
  CLI::App* cmd = app.add_subcommand(
      "check", "Simulate a scenario's physics only and report unplanned contacts, stuck spans and "
               "physical faults without effect (exit 2 when the run would be invalid)");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--seed", args->seed, "Override the scenario seed")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quick", args->quick, "Use the scenario's quick (CI) variant");
  cmd->add_option("--set", args->sets, "Override any scenario key: key.path=value");
  cmd->callback([args, &rc] {
    const Scenario s = loadFromArgs(*args);
    sim::SimConfig cfg = s.sim;
    cfg.camera.enabled = false;  // nothing rendered: the audit reads the physics alone
    cfg.gnss.enabled = false;
    sim::Simulator sim(cfg);
    std::vector<Measurement> batch;
    while (sim.next(batch)) batch.clear();
    const RunValidity v = judgeRun(sim.physicsAudit(), cfg);
    std::cout << fmt::format("scenario {} (seed {}{}): {:g} s simulated -> {}\n", s.name, cfg.seed,
                             s.quick ? ", quick" : "", cfg.duration_s, v.valid() ? "valid" : "INVALID");
    for (const auto& e : v.effects) std::cout << "  " << e << "\n";
    for (const auto& p : v.problems) std::cout << "  problem: " << p << "\n";
    rc = v.valid() ? 0 : 2;
  });
}

}  // namespace
}  // namespace gf::cli

GF_REGISTER_COMMAND(check, gf::cli::setupCheck);
