// Monte-Carlo summary of a suite run on several seeds (`groundfusion suite --seeds N`): per
// scenario the pass rate, the invalid runs, and mean ± std of every check value and of the
// figures the issue tracker asks for (ATE under both gauges, coverage, detection per frame and
// per event). montecarlo.md and montecarlo.json.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/report/suite_summary.hpp"

namespace gf {

struct SeededEntry {
  SuiteEntry run;
  int seed = 0;
};

/// Mean, sample standard deviation, min, max and count of the finite values (count 0: empty).
struct Spread {
  double mean = 0, std = 0, min = 0, max = 0;
  int count = 0;
};
Spread spreadOf(const std::vector<double>& v);
/// "0.123 ± 0.004" (4 significant digits; "—" for no values).
std::string formatSpread(const Spread& s);

/// The per-scenario statistics (one object per scenario file, in the entries' order).
nlohmann::json monteCarloJson(const std::vector<SeededEntry>& entries, bool quick);
/// Writes montecarlo.json and montecarlo.md into out_dir (atomically); `command` is printed in
/// the markdown as the way to reproduce it.
void writeMonteCarloSummary(const std::string& out_dir, const std::vector<SeededEntry>& entries, bool quick,
                            const std::string& command);

}  // namespace gf
