// compare.md and compare.json of `groundfusion compare` (ab_compare.hpp).
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "scenarios/report/ab_compare.hpp"

namespace gf {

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
