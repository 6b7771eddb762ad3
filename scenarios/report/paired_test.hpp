// Paired significance tests for A/B comparisons over seeds (same seed = same sensor data, so
// runs pair up). Exact, distribution-free tests: a handful of seeds and skewed error figures
// (ATE) are the normal case, where a t-test's normality assumption does not hold.
#pragma once

#include <vector>

namespace gf {

/// Two-sided exact p-value of the Wilcoxon signed-rank test on paired differences. Zero and NaN
/// differences are dropped (Wilcoxon's convention), +-inf ranks above every finite one, ties
/// share their average rank and the null
/// distribution is enumerated exactly over those ranks. No nonzero difference: 1.
double wilcoxonSignedRankP(const std::vector<double>& differences);

/// Sum of the ranks of the positive differences minus that of the negative ones (its sign says
/// which way the pairs moved; 0 for no nonzero difference).
double signedRankBalance(const std::vector<double>& differences);

/// Two-sided exact McNemar test: `only_a` pairs pass in A alone, `only_b` in B alone; the
/// binomial(only_a + only_b, 1/2) tail, doubled. No discordant pair: 1.
double mcnemarExactP(int only_a, int only_b);

/// Holm's step-down adjustment of a family of p-values (same order as given), controlling the
/// family-wise error rate.
std::vector<double> holmAdjust(const std::vector<double>& p);

}  // namespace gf
