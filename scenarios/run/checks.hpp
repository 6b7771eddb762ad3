// The scenario's checks evaluated on a run's metrics: each gives name, value, bound, passed.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/core/scenario.hpp"
#include "scenarios/run/figures.hpp"

namespace gf {

struct CheckResult {
  std::string name;       // e.g. "accuracy.ate_rmse_m", "init.mode", "beats.wheel_odometry"
  nlohmann::json value;   // measured (number, string, or null when it could not be measured)
  nlohmann::json bound;   // what it had to satisfy
  bool passed = false;
  std::string detail;     // human-readable explanation
  // False when the run lacks what the check compares against (ground truth, labels, fault
  // timeline, masks, a baseline that did not run): neither passed nor failed, said in detail.
  // An estimator that gives nothing to grade (never initialized, no trajectory) is measured: it fails.
  bool measured = true;
  // Which way the value improves, "lower" or "higher" ("" for a word such as init.mode):
  // `groundfusion compare` needs it to call a change between two versions better or worse.
  std::string better = {};

  /// "passed", "failed" or "not_measured".
  const char* status() const { return !measured ? "not_measured" : passed ? "passed" : "failed"; }
  nlohmann::json toJson() const {
    nlohmann::json j = {{"name", name},     {"value", value},   {"bound", bound},
                        {"passed", passed}, {"status", status()}, {"detail", detail}};
    if (!better.empty()) j["better"] = better;
    return j;
  }
};

/// A check that cannot be measured on this run: `why` names what is missing.
CheckResult notMeasured(const std::string& name, const nlohmann::json& bound, const std::string& why);

/// The scenario's checks on a run's figures (figures.hpp); `baselines` by name, an estimator
/// variant's ENU trajectory as "<name>_enu". The last check is always "coverage"
/// (metrics.coverage.share >= checks.coverage_min).
std::vector<CheckResult> evaluateChecks(const Checks& checks, const RunMetrics& metrics, const BaselineTable& baselines);

}  // namespace gf
