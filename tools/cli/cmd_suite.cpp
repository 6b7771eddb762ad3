// groundfusion suite: many scenarios in parallel processes; summary.md, summary.json, junit.xml.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "estimator/io/strict_yaml.hpp"
#include "scenarios/report/suite_summary.hpp"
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

/// Starts `groundfusion run FILE --out DIR/<stem> --quiet ...` as a child; returns its pid.
pid_t launch(const std::string& file, const SuiteArgs& a) {
  std::vector<std::string> argv{"/proc/self/exe", "run", file, "--quiet", "--out",
                                a.out + "/" + fs::path(file).stem().string()};
  if (a.quick) argv.push_back("--quick");
  for (const auto& s : a.sets) { argv.push_back("--set"); argv.push_back(s); }
  const std::string log = a.out + "/" + fs::path(file).stem().string() + ".log";
  const pid_t pid = fork();
  if (pid == 0) {
    std::FILE* f = std::freopen(log.c_str(), "w", stdout);
    if (f) dup2(fileno(stdout), fileno(stderr));
    std::vector<char*> cargv;
    for (auto& s : argv) cargv.push_back(s.data());
    cargv.push_back(nullptr);
    execv(cargv[0], cargv.data());
    _exit(127);
  }
  if (pid < 0) throw std::runtime_error("suite: fork failed");
  return pid;
}

int runSuite(const SuiteArgs& a) {
  const auto files = scenarioFiles(a.inputs);
  fs::create_directories(a.out);
  const auto t0 = std::chrono::steady_clock::now();
  std::map<pid_t, std::string> running;
  std::vector<SuiteEntry> entries;
  std::size_t next = 0;
  while (next < files.size() || !running.empty()) {
    while (next < files.size() && int(running.size()) < a.jobs) {
      running[launch(files[next], a)] = files[next];
      ++next;
    }
    int status = 0;
    const pid_t done = wait(&status);
    if (done < 0) break;
    const std::string file = running[done];
    running.erase(done);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    entries.push_back(loadSuiteEntry(file, a.out + "/" + fs::path(file).stem().string(), code));
    std::cout << "  " << (code == 0 ? "pass" : "FAIL") << "  " << file << " (exit " << code << ")\n";
  }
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
