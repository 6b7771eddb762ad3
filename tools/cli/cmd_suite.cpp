// groundfusion suite: many scenarios in parallel processes; summary.md, summary.json, junit.xml.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "estimator/io/strict_yaml.hpp"
#include "scenarios/core/scenario.hpp"
#include "scenarios/report/montecarlo_summary.hpp"
#include "scenarios/report/suite_summary.hpp"
#include "tools/cli/child_runs.hpp"
#include "tools/cli/commands.hpp"

namespace gf::cli {
namespace fs = std::filesystem;
namespace {

struct SuiteArgs {
  std::vector<std::string> inputs{"scenarios"};
  std::string out = "runs/suite";
  int jobs = 1;
  bool quick = false;
  std::vector<std::string> sets;
  int seeds = 0;  // > 0: Monte-Carlo, each scenario on its own seed and the next seeds-1
};

std::vector<std::string> scenarioFiles(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const auto& in : inputs) {
    if (fs::is_directory(in)) {
      std::vector<std::string> dir;
      for (const auto& e : fs::directory_iterator(in))
        if (e.path().extension() == ".yaml") dir.push_back(e.path().string());
      std::sort(dir.begin(), dir.end());
      files.insert(files.end(), dir.begin(), dir.end());
    } else if (fs::is_regular_file(in)) {
      files.push_back(in);
    } else {
      throw InputError(in + ": no such scenario file or folder");
    }
  }
  if (files.empty()) throw InputError("suite: no scenario files found");
  return files;
}

/// `suite --seeds N`: every scenario on N seeds (its own, then the next N-1), one run folder per
/// seed, and the Monte-Carlo summary beside the usual one (which lists every run). Resumable: a
/// run whose folder holds a complete results.json is not run again.
int runMonteCarlo(const SuiteArgs& a, const std::vector<std::string>& files) {
  std::vector<ChildRun> runs;
  std::vector<std::size_t> run_entry;  // entry index of each child run
  std::vector<SeededEntry> entries;
  for (const auto& file : files) {
    const Scenario s = loadScenario(file, a.quick, a.sets);
    for (int k = 0; k < a.seeds; ++k) {
      const int seed = static_cast<int>(s.sim.seed) + k;
      const std::string dir = a.out + "/" + fs::path(file).stem().string() + "/seed" + std::to_string(seed);
      ChildRun r{{"run", file, "--quiet", "--require-all", "--out", dir, "--seed", std::to_string(seed)}, dir + ".log"};
      if (a.quick) r.args.push_back("--quick");
      for (const auto& x : a.sets) { r.args.push_back("--set"); r.args.push_back(x); }
      fs::create_directories(fs::path(dir).parent_path());
      entries.push_back({loadSuiteEntry(file, dir, 0), seed});
      const int done = finishedExitCode(entries.back().run.results);
      if (done >= 0) {
        entries.back().run.exit_code = done;
        continue;
      }
      runs.push_back(r);
      run_entry.push_back(entries.size() - 1);
    }
  }
  if (runs.size() < entries.size())
    std::cout << "suite: " << entries.size() - runs.size() << " of " << entries.size()
              << " runs already complete (results.json), not run again\n";
  const auto t0 = std::chrono::steady_clock::now();
  runChildren(runs, a.jobs, [&](std::size_t k, int code) {
    SeededEntry& e = entries[run_entry[k]];
    e.run = loadSuiteEntry(e.run.file, e.run.run_dir, code);
    std::cout << "  " << (code == 0 ? "pass" : code == 2 ? "INVALID/ERROR" : "FAIL") << "  " << e.run.file
              << " seed " << e.seed << " (exit " << code << ")\n";
  });
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<SuiteEntry> flat;
  flat.reserve(entries.size());
  for (const auto& e : entries) flat.push_back(e.run);
  writeSuiteSummary(a.out, flat, wall_s, a.jobs);
  std::string cmd = "groundfusion suite";
  for (const auto& f : a.inputs) cmd += " " + f;
  cmd += " --seeds " + std::to_string(a.seeds) + (a.quick ? " --quick" : "") + " --jobs " + std::to_string(a.jobs);
  for (const auto& x : a.sets) cmd += " --set " + x;
  writeMonteCarloSummary(a.out, entries, a.quick, cmd);
  std::cout << "suite: " << entries.size() << " runs in " << wall_s << " s with " << a.jobs << " jobs; "
            << a.out << "/montecarlo.md\n";
  // Gating: each gating scenario must pass on >= 90 % of its seeds (9 of 10).
  const nlohmann::json mc = monteCarloJson(entries, a.quick);
  int rc = 0;
  for (const auto& s : mc["scenarios"])
    if (s.value("gating", true) && s["passed"].get<int>() * 10 < 9 * s["runs"].get<int>()) {
      std::cout << "  below 90 %: " << s["file"].get<std::string>() << " passed " << s["passed"] << " of "
                << s["runs"] << "\n";
      rc = 1;
    }
  return rc;
}

int runSuite(const SuiteArgs& a) {
  const auto files = scenarioFiles(a.inputs);
  fs::create_directories(a.out);
  if (a.seeds > 0) return runMonteCarlo(a, files);
  std::vector<ChildRun> runs;
  for (const auto& file : files) {
    const std::string dir = a.out + "/" + fs::path(file).stem().string();
    ChildRun r{{"run", file, "--quiet", "--require-all", "--out", dir}, dir + ".log"};
    if (a.quick) r.args.push_back("--quick");
    for (const auto& s : a.sets) { r.args.push_back("--set"); r.args.push_back(s); }
    runs.push_back(r);
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<SuiteEntry> entries(files.size());
  runChildren(runs, a.jobs, [&](std::size_t i, int code) {
    entries[i] = loadSuiteEntry(files[i], runs[i].args[5], code);
    std::cout << "  " << (code == 0 ? "pass" : "FAIL") << "  " << files[i] << " (exit " << code << ")\n";
  });
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeSuiteSummary(a.out, entries, wall_s, a.jobs);
  std::cout << "suite: " << entries.size() << " scenarios in " << wall_s << " s with " << a.jobs
            << " jobs; summary in " << a.out << "/summary.md\n";
  for (const auto& e : entries)
    if (e.gating && e.exit_code != 0) return 1;
  return 0;
}

void setupSuite(CLI::App& app, int& rc) {
  auto a = std::make_shared<SuiteArgs>();
  CLI::App* cmd = app.add_subcommand("suite", "Run many scenarios in parallel and summarise");
  cmd->add_option("inputs", a->inputs, "Scenario files or folders (default: scenarios)");
  cmd->add_option("--out", a->out, "Output folder");
  cmd->add_option("--jobs,-j", a->jobs, "Parallel processes")->check(CLI::Range(1, 64));
  cmd->add_flag("--quick", a->quick, "Quick variants");
  cmd->add_option("--set", a->sets, "Override for every scenario: key.path=value");
  cmd->add_option("--seeds", a->seeds,
                  "Monte-Carlo: run each scenario on N seeds (its own and the next N-1); montecarlo.md, "
                  ".json; exit 1 when a gating scenario passes on fewer than 90 % of them")
      ->check(CLI::Range(1, 1000));
  cmd->callback([a, &rc] { rc = runSuite(*a); });
}

}  // namespace
}  // namespace gf::cli

GF_REGISTER_COMMAND(suite, gf::cli::setupSuite);
