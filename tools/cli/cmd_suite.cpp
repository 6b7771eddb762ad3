// groundfusion suite: many scenarios in parallel processes; summary.md, summary.json, junit.xml.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "estimator/io/strict_yaml.hpp"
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

int runSuite(const SuiteArgs& a) {
  const auto files = scenarioFiles(a.inputs);
  fs::create_directories(a.out);
  std::vector<ChildRun> runs;
  for (const auto& file : files) {
    const std::string dir = a.out + "/" + fs::path(file).stem().string();
    ChildRun r{{"run", file, "--quiet", "--out", dir}, dir + ".log"};
    if (a.quick) r.args.push_back("--quick");
    for (const auto& s : a.sets) { r.args.push_back("--set"); r.args.push_back(s); }
    runs.push_back(r);
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<SuiteEntry> entries(files.size());
  runChildren(runs, a.jobs, [&](std::size_t i, int code) {
    entries[i] = loadSuiteEntry(files[i], runs[i].args[4], code);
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
  cmd->callback([a, &rc] { rc = runSuite(*a); });
}

}  // namespace
}  // namespace gf::cli

GF_REGISTER_COMMAND(suite, gf::cli::setupSuite);
