// Summary of a parameter sweep / Monte-Carlo study: one row per run (sweep.csv), and per
// parameter combination the pass rate and ATE statistics over seeds (sweep.md, sweep.json).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gf {

struct SweepRun {
  std::vector<std::pair<std::string, std::string>> params;  // key=value of this combination
  int seed = 0;
  int exit_code = 0;
  nlohmann::json results;  // results.json, null when missing
};

void writeSweepSummary(const std::string& out_dir, const std::vector<SweepRun>& runs);

/// Cartesian product of "key=v1,v2,..." specs; throws InputError on a malformed spec.
std::vector<std::vector<std::pair<std::string, std::string>>> expandGrid(const std::vector<std::string>& specs);

}  // namespace gf
