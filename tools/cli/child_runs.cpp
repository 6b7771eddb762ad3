#include "tools/cli/child_runs.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <map>
#include <stdexcept>

namespace gf::cli {
namespace {

pid_t launch(const ChildRun& r) {
  std::cout.flush();
  std::vector<std::string> argv{"/proc/self/exe"};
  argv.insert(argv.end(), r.args.begin(), r.args.end());
  std::fflush(stdout);  // the child must not inherit (and repeat) unflushed output
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid == 0) {
    if (std::freopen(r.log.c_str(), "w", stdout)) dup2(fileno(stdout), fileno(stderr));
    std::vector<char*> cargv;
    for (auto& s : argv) cargv.push_back(s.data());
    cargv.push_back(nullptr);
    execv(cargv[0], cargv.data());
    _exit(127);
  }
  if (pid < 0) throw std::runtime_error("cannot fork a child run");
  return pid;
}

}  // namespace

std::vector<int> runChildren(const std::vector<ChildRun>& runs, int jobs,
                             const std::function<void(std::size_t, int)>& done) {
  std::vector<int> codes(runs.size(), -1);
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  while (next < runs.size() || !running.empty()) {
    while (next < runs.size() && int(running.size()) < jobs) running[launch(runs[next])] = next, ++next;
    int status = 0;
    const pid_t pid = wait(&status);
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t i = it->second;
    running.erase(it);
    codes[i] = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    done(i, codes[i]);
  }
  return codes;
}

}  // namespace gf::cli
