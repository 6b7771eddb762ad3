// Runs `groundfusion run ...` child processes, at most `jobs` at a time (suite, sweep).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace gf::cli {

struct ChildRun {
  std::vector<std::string> args;  // arguments after the program name, e.g. {"run", "x.yaml", ...}
  std::string log;                // stdout + stderr go here
};

/// Runs every child (this same executable), `jobs` in parallel; calls `done(index, exit_code)`
/// as each finishes. Returns the exit codes in input order.
std::vector<int> runChildren(const std::vector<ChildRun>& runs, int jobs,
                             const std::function<void(std::size_t, int)>& done);

}  // namespace gf::cli
