#include "scenarios/report/paired_test.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gf {
namespace {

/// Ranks (1-based, ties averaged) of |d| for the nonzero differences, doubled so they are
/// integers; the sign of each difference beside it.
struct Ranked {
  std::vector<int> twice_rank;
  std::vector<int> sign;
};

Ranked rank(const std::vector<double>& d) {
  std::vector<double> nz;
  for (double x : d)
    if (!std::isnan(x) && x != 0.0) nz.push_back(x);  // an infinite difference ranks highest
  std::vector<std::size_t> idx(nz.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return std::fabs(nz[a]) < std::fabs(nz[b]); });
  Ranked r{std::vector<int>(nz.size()), std::vector<int>(nz.size())};
  for (std::size_t i = 0; i < idx.size();) {
    std::size_t j = i;
    while (j + 1 < idx.size() && std::fabs(nz[idx[j + 1]]) == std::fabs(nz[idx[i]])) ++j;
    const int twice = static_cast<int>(i + 1 + j + 1);  // 2 x average of ranks i+1 .. j+1
    for (std::size_t k = i; k <= j; ++k) {
      r.twice_rank[idx[k]] = twice;
      r.sign[idx[k]] = nz[idx[k]] > 0 ? 1 : -1;
    }
    i = j + 1;
  }
  return r;
}

}  // namespace

double signedRankBalance(const std::vector<double>& differences) {
  const Ranked r = rank(differences);
  double s = 0;
  for (std::size_t i = 0; i < r.sign.size(); ++i) s += r.sign[i] * r.twice_rank[i] / 2.0;
  return s;
}

double wilcoxonSignedRankP(const std::vector<double>& differences) {
  const Ranked r = rank(differences);
  const std::size_t n = r.sign.size();
  if (n == 0) return 1.0;
  int total = 0, w_plus = 0;
  for (std::size_t i = 0; i < n; ++i) {
    total += r.twice_rank[i];
    if (r.sign[i] > 0) w_plus += r.twice_rank[i];
  }
  // Under the null every sign is +/- with probability 1/2: the distribution of W+ (in doubled
  // ranks) by dynamic programming over the ranks, as probabilities to stay finite for any n.
  std::vector<double> dist(static_cast<std::size_t>(total) + 1, 0.0);
  dist[0] = 1.0;
  std::size_t reach = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto w = static_cast<std::size_t>(r.twice_rank[i]);
    for (std::size_t s = reach + 1; s-- > 0;) {
      dist[s + w] += dist[s] * 0.5;
      dist[s] *= 0.5;
    }
    reach += w;
  }
  // Two-sided: twice the smaller tail at the observed W+ (the distribution is symmetric about total/2).
  const int w = std::min(w_plus, total - w_plus);
  double tail = 0;
  for (int s = 0; s <= w; ++s) tail += dist[static_cast<std::size_t>(s)];
  return std::min(1.0, 2.0 * tail);
}

double mcnemarExactP(int only_a, int only_b) {
  const int n = only_a + only_b;
  if (n == 0) return 1.0;
  const int k = std::min(only_a, only_b);
  double tail = 0;
  for (int i = 0; i <= k; ++i) tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0));
  return std::min(1.0, 2.0 * tail);
}

std::vector<double> holmAdjust(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> idx(m);
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> out(m);
  double running = 0;
  for (std::size_t k = 0; k < m; ++k) {
    running = std::max(running, std::min(1.0, double(m - k) * p[idx[k]]));
    out[idx[k]] = running;
  }
  return out;
}

}  // namespace gf
