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

  nlohmann::json toJson() const {
    return {{"name", name}, {"value", value}, {"bound", bound}, {"passed", passed}, {"detail", detail}};
  }
};

/// The scenario's checks on a run's figures (figures.hpp); `baselines` by name, an estimator
/// variant's ENU trajectory as "<name>_enu". The last check is always "coverage"
/// (metrics.coverage.share >= checks.coverage_min).
std::vector<CheckResult> evaluateChecks(const Checks& checks, const RunMetrics& metrics, const BaselineTable& baselines);

}  // namespace gf
