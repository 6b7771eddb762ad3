#include "scenarios/report/timeline_plot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "scenarios/core/data_paths.hpp"

extern char** environ;

namespace gf {
namespace fs = std::filesystem;

bool writeTimelinePlot(const std::string& run_dir, const std::string& align_mode, const std::string& title) {
  const char* skip = std::getenv("GF_NO_TIMELINE_PLOT");
  if (skip && std::string(skip) == "1") return false;
  const std::string python = "/usr/bin/python3";
  std::string script;
  try {
    script = dataRoot() + "/tools/plot_run.py";
  } catch (const std::exception&) {
    return false;
  }
  if (!fs::exists(python) || !fs::exists(script)) return false;
  fs::create_directories(run_dir + "/plots");
  const std::string log = run_dir + "/plots/timeline.log";
  std::vector<std::string> args{python, script, run_dir, "--align", align_mode, "--title", title};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, python.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return false;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return false;
  }
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(run_dir + "/plots/timeline.png");
  if (ok) fs::remove(log);
  return ok;
}

}  // namespace gf
