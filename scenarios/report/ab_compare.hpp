// A/B comparison of two estimator versions or configurations over the same scenarios and seeds
// (`groundfusion compare A_DIR B_DIR`): per scenario and figure, mean ± std of A and B, the
// paired difference and its significance (Wilcoxon signed-rank over seeds; McNemar for the
// pass/fail verdict), and a verdict. The testbed's CI use: exit 1 when a gating figure got
// significantly worse.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/report/compare_inputs.hpp"
#include "scenarios/report/montecarlo_summary.hpp"

namespace gf {

struct CompareOptions {
  // Significance level, family-wise (Holm) over the distinct gating figures: figures of one
  // scenario with the same paired differences (the ATE check, beats.* and its regression bound
  // are one number) are one test.
  double alpha = 0.05;
  double min_effect = 0.0;   // a change smaller than this share of |mean A| is no change
};

struct CompareRow {
  std::string group, label, figure;
  bool gating = false;       // a check (or the pass verdict) of a gating scenario
  std::string better;        // "lower" / "higher"
  int pairs = 0;             // seeds with the figure on both sides
  Spread a, b;               // over the values there are
  int a_failed = 0, b_failed = 0;  // pairs whose check failed without a value (ranked worst)
  double mean_diff = 0;      // mean of B - A over the pairs; NaN when a pair has a failure without value
  double p = 1, p_holm = 1;  // p_holm: adjusted over the gating rows (= p for the others)
  std::string verdict;       // "better", "worse", "no significant change", "not measured"
  std::vector<double> diffs; // B - A per pair: rows of one scenario with equal diffs are one test
};

struct CompareResult {
  std::vector<CompareRow> rows;
  std::vector<std::string> notes;  // unpaired runs, groups on one side only, too few seeds
  int family = 0;                  // distinct gating tests Holm adjusts over
  bool underpowered = false;       // too few seeds for any of them to reach the level
  bool any_gating_worse = false;
};

CompareResult compareRuns(const std::vector<CompareRun>& a, const std::vector<CompareRun>& b, const CompareOptions& o);

std::string compareMarkdown(const CompareResult& r, const CompareOptions& o, const std::string& a_dir,
                            const std::string& b_dir);
nlohmann::json compareJson(const CompareResult& r, const CompareOptions& o, const std::string& a_dir,
                           const std::string& b_dir);

}  // namespace gf
