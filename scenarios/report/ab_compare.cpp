#include "scenarios/report/ab_compare.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "estimator/io/strict_yaml.hpp"
#include "scenarios/report/paired_test.hpp"

namespace gf {
namespace fs = std::filesystem;
namespace {

constexpr int kNoSeed = std::numeric_limits<int>::min();

struct Figure {
  std::string name;
  double value;
  std::string better;
  bool check;
};

const nlohmann::json* at(const nlohmann::json& j, std::initializer_list<const char*> keys) {
  const nlohmann::json* p = &j;
  for (const char* k : keys) {
    if (!p->is_object() || !p->contains(k)) return nullptr;
    p = &(*p)[k];
  }
  return p;
}

double num(const nlohmann::json* p) { return p && p->is_number() ? p->get<double>() : std::nan(""); }

/// The checks with a number and a direction, then the accuracy figures beside them that no
/// check of the run already holds.
std::vector<Figure> figuresOf(const nlohmann::json& r) {
  std::vector<Figure> out;
  std::set<std::string> checked;
  if (const auto* checks = at(r, {"checks"}); checks && checks->is_array())
    for (const auto& c : *checks) {
      const std::string better = c.value("better", "");
      checked.insert(c.value("name", ""));
      if (better.empty()) continue;
      double v = num(at(c, {"value"}));
      // Measured and failed without a value (a detector that never fired has no latency): the
      // worst value there is, so the pair ranks as the largest change rather than dropping out.
      if (std::isnan(v) && c.value("status", "") == "failed")
        v = better == "lower" ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
      out.push_back({c.value("name", "?"), v, better, true});
    }
  struct Extra {
    const char* name;
    double value;
    const char* same_as_check;
  };
  const Extra extra[] = {
      {"ATE [m]", num(at(r, {"metrics", "ate_rmse_m"})), "accuracy.ate_rmse_m"},
      {"ATE se3 [m]", num(at(r, {"metrics", "ate_by_alignment", "se3", "ate_rmse_m"})), ""},
      {"rotation ATE [deg]", num(at(r, {"metrics", "ate_rot_rmse_deg"})), ""},
      {"RPE 1 s [m]", num(at(r, {"metrics", "rpe_1s_m"})), ""},
      {"vertical drift, absolute [m]", std::fabs(num(at(r, {"metrics", "drift_z_m"}))), ""},
      {"init time [s]", num(at(r, {"metrics", "init_time_s"})), "init.time_s"}};
  for (const auto& e : extra)
    if (!*e.same_as_check || !checked.count(e.same_as_check)) out.push_back({e.name, e.value, "lower", false});
  return out;
}

nlohmann::json parseFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
}

std::vector<CompareRun> fromSweep(const std::string& path) {
  const nlohmann::json j = parseFile(path);
  if (!j.is_array()) throw InputError(path + ": expected a list of runs");
  std::string scenario = "sweep";
  std::set<std::size_t> combos;
  for (const auto& e : j) {
    if (const auto* s = at(e, {"results", "scenario"}); s && s->is_string()) scenario = s->get<std::string>();
    if (const auto* c = at(e, {"combo_index"}); c && c->is_number_unsigned()) combos.insert(c->get<std::size_t>());
  }
  std::vector<CompareRun> out;
  for (std::size_t k = 0; k < j.size(); ++k) {
    const auto& e = j[k];
    const std::string where = path + ": run " + std::to_string(k);
    const auto* seed = at(e, {"seed"});
    const auto* combo = at(e, {"combo_index"});
    if (!seed || !seed->is_number_integer() || !combo || !combo->is_number_unsigned())
      throw InputError(where + ": expected seed and combo_index");
    CompareRun r;
    r.group = scenario + "#" + std::to_string(combo->get<std::size_t>());
    r.label = combos.size() > 1 ? scenario + " " + e.value("combination", "") : scenario;
    r.seed = seed->get<int>();
    r.exit_code = e.value("exit_code", 0);
    r.results = e.value("results", nlohmann::json());
    out.push_back(r);
  }
  return out;
}

std::vector<CompareRun> fromSuite(const std::string& path) {
  const nlohmann::json j = parseFile(path);
  const auto* runs = at(j, {"runs"});
  if (!runs || !runs->is_array()) throw InputError(path + ": expected an object with a list 'runs'");
  std::vector<CompareRun> out;
  for (std::size_t k = 0; k < runs->size(); ++k) {
    const auto& e = (*runs)[k];
    const std::string where = path + ": runs[" + std::to_string(k) + "]";
    if (!e.is_object() || !e.contains("file") || !e["file"].is_string()) throw InputError(where + ": expected 'file'");
    CompareRun r;
    r.exit_code = e.value("exit_code", 0);
    r.results = e.value("results", nlohmann::json());
    const std::string stem = fs::path(e["file"].get<std::string>()).stem().string();
    r.group = r.label = r.results.is_object() ? r.results.value("scenario", stem) : stem;
    // A run without results.json: its seed from a Monte-Carlo run folder's name (".../seed<N>").
    static const std::regex seed_dir(R"(seed(\d+)/?$)");
    std::smatch m;
    const std::string run_dir = e.value("run_dir", "");
    if (const auto* s = at(r.results, {"seed"}); s && s->is_number_integer()) r.seed = s->get<int>();
    else if (std::regex_search(run_dir, m, seed_dir)) r.seed = std::stoi(m[1].str());
    else r.seed = kNoSeed;
    out.push_back(r);
  }
  return out;
}

bool passed(const CompareRun& r) { return r.exit_code == 0 && r.results.is_object() && r.results.value("passed", false); }

struct Paired {
  std::string label;
  bool gating = false;
  std::map<int, std::pair<const CompareRun*, const CompareRun*>> by_seed;
};

CompareRow numericRow(const Paired& g, const std::string& name, const std::string& better, bool check) {
  CompareRow row;
  row.group = row.label = g.label;
  row.figure = name;
  row.gating = check && g.gating;
  row.better = better;
  std::vector<double> va, vb, d;
  for (const auto& [seed, ab] : g.by_seed) {
    if (!ab.first || !ab.second) continue;
    const auto find = [&](const CompareRun* r) {
      for (const auto& f : figuresOf(r->results))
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
    const bool pa = passed(*ab.first), pb = passed(*ab.second);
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

std::vector<CompareRun> readCompareRuns(const std::string& dir) {
  if (fs::is_regular_file(dir + "/summary.json")) return fromSuite(dir + "/summary.json");
  if (fs::is_regular_file(dir + "/sweep.json")) return fromSweep(dir + "/sweep.json");
  throw InputError(dir + ": neither summary.json (a suite's output) nor sweep.json (a sweep's, or `sweep merge`'s)");
}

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
    std::vector<std::pair<std::string, Figure>> figs;  // name -> first seen, A's order first
    std::set<std::string> seen;
    for (const auto& [seed, ab] : g.by_seed)
      for (const CompareRun* r : {ab.first, ab.second})
        if (r)
          for (const auto& f : figuresOf(r->results))
            if (seen.insert(f.name).second) figs.emplace_back(f.name, f);
    for (const auto& [name, f] : figs) res.rows.push_back(numericRow(g, name, f.better, f.check));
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

std::string compareMarkdown(const CompareResult& r, const CompareOptions& o, const std::string& a_dir,
                            const std::string& b_dir) {
  const auto cell = [](const Spread& s, int failed) {
    return failed ? fmt::format("{} ({} failed, no value)", formatSpread(s), failed) : formatSpread(s);
  };
  int gating = 0, worse = 0, better = 0;
  for (const auto& row : r.rows) {
    gating += row.gating;
    worse += row.gating && row.verdict == "worse";
    better += row.gating && row.verdict == "better";
  }
  std::ostringstream md;
  md << "# A/B comparison\n\nA: `" << a_dir << "`; B: `" << b_dir << "`. Runs pair up by seed (same seed, same "
     << "sensor data). Each figure: the two-sided exact Wilcoxon signed-rank test on B − A over the pairs; the "
     << "pass verdict: the exact McNemar test. Level " << o.alpha << ", family-wise by Holm's method over the "
     << r.family << " distinct tests among the " << gating << " gating figures (the checks and pass verdicts of "
     << "gating scenarios; figures of a scenario with the same paired differences are one test); other figures "
     << "are judged on their own p."
     << (o.min_effect > 0 ? fmt::format(" A change below {:g} % of |mean A| is no change.", 100 * o.min_effect) : "")
     << "\n\n**" << (r.any_gating_worse ? "Worse" : r.underpowered ? "Not measured (too few seeds, see the notes)" : "Not worse")
     << "**: " << worse << " gating figures significantly "
     << "worse, " << better << " better.\n";
  std::string group;
  for (const auto& row : r.rows) {
    if (row.group != group) {
      group = row.group;
      md << "\n## " << row.label << "\n\n| figure | gating | pairs | A mean ± std | B mean ± std | B − A | p | "
         << "p (Holm) | verdict |\n|---|---|---|---|---|---|---|---|---|\n";
    }
    md << fmt::format("| {} | {} | {} | {} | {} | {} | {:.3g} | {} | {} |\n", row.figure,
                      row.gating ? "yes" : "no", row.pairs, cell(row.a, row.a_failed), cell(row.b, row.b_failed),
                      std::isnan(row.mean_diff) ? std::string("—") : fmt::format("{:+.4g}", row.mean_diff),
                      row.p, row.gating ? fmt::format("{:.3g}", row.p_holm) : std::string("—"),
                      row.verdict == "worse" || row.verdict == "better" ? "**" + row.verdict + "**" : row.verdict);
  }
  if (!r.notes.empty()) {
    md << "\n## Notes\n\n";
    for (const auto& n : r.notes) md << "- " << n << "\n";
  }
  return md.str();
}

nlohmann::json compareJson(const CompareResult& r, const CompareOptions& o, const std::string& a_dir,
                           const std::string& b_dir) {
  const auto spread = [](const Spread& s) {
    return nlohmann::json{{"mean", s.mean}, {"std", s.std}, {"count", s.count}};
  };
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows)
    rows.push_back({{"scenario", row.label}, {"figure", row.figure}, {"gating", row.gating}, {"better", row.better},
                    {"pairs", row.pairs}, {"a", spread(row.a)}, {"b", spread(row.b)},
                    {"a_failed_without_value", row.a_failed}, {"b_failed_without_value", row.b_failed}, {"mean_diff", row.mean_diff},
                    {"p", row.p}, {"p_holm", row.p_holm}, {"verdict", row.verdict}});
  return {{"a", a_dir}, {"b", b_dir}, {"alpha", o.alpha}, {"min_effect", o.min_effect},
          {"any_gating_worse", r.any_gating_worse}, {"family", r.family},
          {"underpowered", r.underpowered}, {"rows", rows}, {"notes", r.notes}};
}

}  // namespace gf
