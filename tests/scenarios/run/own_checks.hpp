// Test helper: the scenario's own checks, without the always-on coverage check that
// evaluateChecks appends last (tested on its own in checks_test.cpp).
#pragma once

#include "scenarios/run/checks.hpp"

namespace gf::test {

inline std::vector<CheckResult> ownChecks(const Checks& c, const nlohmann::json& metrics,
                                          const nlohmann::json& baselines) {
  std::vector<CheckResult> r = evaluateChecks(c, metrics, baselines);
  if (!r.empty() && r.back().name == "coverage") r.pop_back();
  return r;
}

}  // namespace gf::test
