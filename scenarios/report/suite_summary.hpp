// Summary of a suite of runs: summary.md, summary.json (one results object per scenario) and
// junit.xml (one test suite per scenario, one test case per check).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gf {

struct SuiteEntry {
  std::string file;          // scenario file
  std::string run_dir;       // its run folder
  int exit_code = 0;         // of `groundfusion run`
  bool gating = true;
  nlohmann::json results;    // results.json, or null when the run produced none
};

/// Reads run_dir/results.json when present.
SuiteEntry loadSuiteEntry(const std::string& file, const std::string& run_dir, int exit_code);
/// Exit code of a finished run from its results.json, for runs that are resumed rather than
/// run again: 0 passed, 1 failed, 2 invalid; -1 when `results` is not a complete results.json
/// (it is written last, atomically, so a killed run leaves none).
int finishedExitCode(const nlohmann::json& results);
void writeSuiteSummary(const std::string& out_dir, const std::vector<SuiteEntry>& entries,
                       double wall_s, int jobs);
/// Escapes &, <, >, " and ' for XML attributes and text.
std::string xmlEscape(const std::string& s);

}  // namespace gf
