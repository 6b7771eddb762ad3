// The two sides of `groundfusion compare`: runs read from a suite's summary.json or a sweep's
// sweep.json, and the figures of one run that are compared (checks with a direction, accuracy
// figures beside them).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gf {

/// A run without results.json whose seed is not known either: it cannot pair up.
constexpr int kNoSeed = std::numeric_limits<int>::min();

/// One run of either side.
struct CompareRun {
  std::string group;  // what pairs across A and B: the scenario (and sweep combination index)
  std::string label;  // shown: the scenario and, for a sweep, its combination
  int seed = 0;       // kNoSeed: unknown
  int exit_code = 0;
  nlohmann::json results;  // results.json, null when the run gave none
};

/// Reads DIR/summary.json (`suite`, also `--seeds N`) or DIR/sweep.json (`sweep`, also after
/// `sweep merge`); throws InputError naming the file and entry otherwise.
std::vector<CompareRun> readCompareRuns(const std::string& dir);

struct ComparedFigure {
  std::string name;
  double value;        // NaN: none; +-inf: the check failed without a value (ranked worst)
  std::string better;  // "lower" / "higher"
  bool check;          // a check of the scenario (gating when the scenario is)
};

/// The checks with a number and a direction, then the accuracy figures beside them that no
/// check of the run already holds.
std::vector<ComparedFigure> comparedFigures(const nlohmann::json& results);

/// The run passed: exit 0 and results.json says so.
bool comparedRunPassed(const CompareRun& r);

}  // namespace gf
