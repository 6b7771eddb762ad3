// Test helpers: the scenario's own checks, without the always-on coverage check that
// evaluateChecks appends last (tested on its own in checks_test.cpp), and figures to feed them.
#pragma once

#include <string>

#include "scenarios/run/checks.hpp"

namespace gf::test {

inline std::vector<CheckResult> ownChecks(const Checks& c, const RunMetrics& metrics,
                                          const BaselineTable& baselines = {}) {
  std::vector<CheckResult> r = evaluateChecks(c, metrics, baselines);
  if (!r.empty() && r.back().name == "coverage") r.pop_back();
  return r;
}

/// A run whose only figure is its ATE (empty: not measured).
inline RunMetrics withAte(Measured ate) {
  RunMetrics m;
  m.accuracy.ate_rmse_m = ate;
  return m;
}

/// A run whose only figure is its ENU RMSE.
inline RunMetrics withEnu(Measured enu_rmse) {
  RunMetrics m;
  m.enu = AccuracyFigures{};
  m.enu->ate_rmse_m = enu_rmse;
  return m;
}

inline BaselineFigures baseline(Measured ate, Measured enu_rmse = std::nullopt) {
  BaselineFigures b;
  b.local.ate_rmse_m = ate;
  if (enu_rmse) {
    b.enu = AccuracyFigures{};
    b.enu->ate_rmse_m = enu_rmse;
  }
  return b;
}

}  // namespace gf::test
