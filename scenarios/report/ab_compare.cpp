#include "scenarios/report/ab_compare.hpp"

#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "estimator/io/strict_yaml.hpp"
#include "scenarios/report/paired_test.hpp"

namespace gf {
namespace {

/// Each run's compared figures, read once from its results.
using FigureCache = std::map<const CompareRun*, std::vector<ComparedFigure>>;

struct Paired {
  std::string label;
  bool gating = false;
  std::map<int, std::pair<const CompareRun*, const CompareRun*>> by_seed;
};

CompareRow numericRow(const Paired& g, const FigureCache& figures, const std::string& name, const std::string& better,
                      bool check) {
  CompareRow row;
  row.group = row.label = g.label;
  row.figure = name;
  row.gating = check && g.gating;
  row.better = better;
  std::vector<double> va, vb, d;
  for (const auto& [seed, ab] : g.by_seed) {
    if (!ab.first || !ab.second) continue;
    const auto find = [&](const CompareRun* r) {
      for (const auto& f : figures.at(r))
        if (f.name == name) return f.value;
      return std::nan("");
    };
    const double x = find(ab.first), y = find(ab.second);
    if (std::isnan(x) || std::isnan(y)) continue;
    va.push_back(x);
    vb.push_back(y);
    d.push_back(x == y ? 0.0 : y - x);  // two failures without a value are a tie, not inf - inf
    row.a_failed += std::isinf(x);
    row.b_failed += std::isinf(y);
  }
  row.diffs = d;
  row.pairs = static_cast<int>(d.size());
  row.a = spreadOf(va);
  row.b = spreadOf(vb);
  // A pair without a value on one side has no size of change: then no mean difference either.
  row.mean_diff = row.a_failed || row.b_failed ? std::nan("") : row.pairs ? row.b.mean - row.a.mean : 0.0;
  row.p = wilcoxonSignedRankP(d);
  // Direction from the signed ranks, the statistic the test is on (not the mean, which one
  // outlying seed can flip).
  const double balance = signedRankBalance(d);
  row.verdict = row.pairs == 0 ? "not measured" : balance == 0 ? "no significant change" : balance > 0 ? "+" : "-";
  return row;
}

CompareRow passRow(const Paired& g) {
  CompareRow row;
  row.group = row.label = g.label;
  row.figure = "passed";
  row.gating = g.gating;
  row.better = "higher";
  int only_a = 0, only_b = 0;
  std::vector<double> va, vb;
  for (const auto& [seed, ab] : g.by_seed) {
    if (!ab.first || !ab.second) continue;
    const bool pa = comparedRunPassed(*ab.first), pb = comparedRunPassed(*ab.second);
    only_a += pa && !pb;
    only_b += pb && !pa;
    va.push_back(pa);
    vb.push_back(pb);
    row.diffs.push_back(double(pb) - double(pa));
  }
  row.pairs = static_cast<int>(va.size());
  row.a = spreadOf(va);
  row.b = spreadOf(vb);
  row.mean_diff = row.pairs ? row.b.mean - row.a.mean : 0.0;
  row.p = mcnemarExactP(only_a, only_b);
  row.verdict = row.pairs == 0 ? "not measured" : only_a == only_b ? "no significant change" : only_b > only_a ? "+" : "-";
  return row;
}

}  // namespace

CompareResult compareRuns(const std::vector<CompareRun>& a, const std::vector<CompareRun>& b, const CompareOptions& o) {
  CompareResult res;
  std::vector<std::string> order;
  std::map<std::string, Paired> groups;
  const auto add = [&](const std::vector<CompareRun>& runs, bool is_a) {
    for (const auto& r : runs) {
      if (r.seed == kNoSeed) {
        res.notes.push_back(fmt::format("{}: a run in {} gave no results.json and names no seed (not paired)", r.label,
                                        is_a ? "A" : "B"));
        continue;
      }
      if (!groups.count(r.group)) order.push_back(r.group);
      Paired& g = groups[r.group];
      if (g.label.empty() || is_a) g.label = r.label;
      g.gating = g.gating || (r.results.is_object() && r.results.value("gating", false));
      auto& slot = g.by_seed[r.seed];
      const CompareRun*& mine = is_a ? slot.first : slot.second;
      if (mine) throw InputError(fmt::format("compare: {} seed {} appears twice in {}", r.label, r.seed, is_a ? "A" : "B"));
      mine = &r;
    }
  };
  add(a, true);
  add(b, false);
  FigureCache figures;
  for (const auto* side : {&a, &b})
    for (const auto& r : *side) figures[&r] = comparedFigures(r.results);
  for (const auto& key : order) {
    const Paired& g = groups[key];
    std::vector<int> only_a, only_b;
    for (const auto& [seed, ab] : g.by_seed) {
      if (!ab.second) only_a.push_back(seed);
      if (!ab.first) only_b.push_back(seed);
    }
    if (!only_a.empty() || !only_b.empty())
      res.notes.push_back(fmt::format("{}: seeds [{}] only in A, [{}] only in B (not paired)", g.label,
                                      fmt::join(only_a, ", "), fmt::join(only_b, ", ")));
    res.rows.push_back(passRow(g));
    std::vector<std::pair<std::string, ComparedFigure>> figs;  // in the order first seen (by seed, A before B)
    std::set<std::string> seen;
    for (const auto& [seed, ab] : g.by_seed)
      for (const CompareRun* r : {ab.first, ab.second})
        if (r)
          for (const auto& f : figures.at(r))
            if (seen.insert(f.name).second) figs.emplace_back(f.name, f);
    for (const auto& [name, f] : figs) res.rows.push_back(numericRow(g, figures, name, f.better, f.check));
  }
  // The family: one test per distinct (scenario, paired differences) among the gating rows.
  std::map<std::pair<std::string, std::vector<double>>, std::size_t> test_of;
  std::vector<double> gp;
  std::vector<std::size_t> member(res.rows.size(), 0);
  int most_pairs = 0;
  for (std::size_t i = 0; i < res.rows.size(); ++i) {
    const CompareRow& r = res.rows[i];
    if (!r.gating) continue;
    const auto [it, fresh] = test_of.emplace(std::make_pair(r.group, r.diffs), gp.size());
    if (fresh) gp.push_back(r.p);
    member[i] = it->second;
    most_pairs = std::max(most_pairs, r.pairs);
  }
  res.family = static_cast<int>(gp.size());
  const auto adj = holmAdjust(gp);
  // Holm's first step needs p < alpha / m, and with n pairs the smallest exact p is 2 / 2^n.
  if (res.family > 0 && std::ldexp(2.0, -most_pairs) * res.family >= o.alpha) {
    res.underpowered = true;
    const int need = static_cast<int>(std::ceil(std::log2(2.0 * res.family / o.alpha)));
    res.notes.push_back(fmt::format("with {} paired seeds and {} distinct gating figures no change can reach level {} "
                                    "(the smallest exact p is 2/2^{}): not measured; run at least {} seeds",
                                    most_pairs, res.family, o.alpha, most_pairs, need));
  }
  for (std::size_t i = 0; i < res.rows.size(); ++i) {
    CompareRow& r = res.rows[i];
    r.p_holm = r.gating ? adj[member[i]] : r.p;
    if (r.verdict != "+" && r.verdict != "-") continue;
    const bool up = r.verdict == "+";
    const bool big = std::isnan(r.mean_diff) || std::fabs(r.mean_diff) >= o.min_effect * std::fabs(r.a.mean);
    if (r.p_holm >= o.alpha || !big) {
      r.verdict = "no significant change";
      continue;
    }
    r.verdict = (up == (r.better == "higher")) ? "better" : "worse";
    if (r.gating && r.verdict == "worse") res.any_gating_worse = true;
  }
  return res;
}

}  // namespace gf
