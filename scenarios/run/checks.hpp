// The scenario's checks evaluated on a run's metrics: each gives name, value, bound, passed.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/core/scenario.hpp"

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

/// `metrics` holds ate_rmse_m, drift_pct, rpe_1m_m, enu_rmse_m (GNSS), init_mode, init_time_s
/// (any may be null), and for GNSS scenarios "gnss" (gnss_eval.hpp: lowspeed_gated_share,
/// fast_gated_share, nlos_rejected_share, enu_drift.{h_drift_pct, baselines.<name>.h_drift_pct});
/// `baselines` maps name -> {"ate_rmse_m": ..., "enu": {"ate_rmse_m": ...}}. The last check is
/// always "coverage" (metrics.coverage.share >= checks.coverage_min).
std::vector<CheckResult> evaluateChecks(const Checks& checks, const nlohmann::json& metrics,
                                        const nlohmann::json& baselines);

}  // namespace gf
