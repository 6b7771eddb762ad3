#include "scenarios/report/ab_compare.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "estimator/io/strict_yaml.hpp"

namespace gf {
namespace {
namespace fs = std::filesystem;

nlohmann::json results(double ate, bool passed, bool gating = true) {
  return {{"scenario", "office3"},
          {"gating", gating},
          {"passed", passed},
          {"checks",
           {{{"name", "accuracy.ate_rmse_m"}, {"value", ate}, {"bound", 0.05}, {"passed", passed}, {"better", "lower"}},
            {{"name", "init.mode"}, {"value", "visual"}, {"bound", "visual"}, {"passed", true}}}},
          {"metrics", {{"ate_rmse_m", ate}, {"rpe_1s_m", ate / 2}}}};
}

/// Ten seeds; B's ATE is A's times `factor` (plus a seed-dependent wiggle when asked).
std::pair<std::vector<CompareRun>, std::vector<CompareRun>> sides(double factor, bool b_fails_half = false) {
  std::vector<CompareRun> a, b;
  for (int s = 1; s <= 10; ++s) {
    const double ate = 0.01 + 0.002 * s;
    a.push_back({"office3", "office3", s, 0, results(ate, true)});
    const bool pass = !(b_fails_half && s % 2 == 0);
    b.push_back({"office3", "office3", s, pass ? 0 : 1, results(ate * factor, pass)});
  }
  return {a, b};
}

const CompareRow& row(const CompareResult& r, const std::string& figure) {
  for (const auto& x : r.rows)
    if (x.figure == figure) return x;
  throw std::runtime_error("no row " + figure);
}

TEST(AbCompare, ConsistentlyWorseGatingFigureFails) {
  const auto [a, b] = sides(1.3);
  const CompareResult r = compareRuns(a, b, {});
  const CompareRow& ate = row(r, "accuracy.ate_rmse_m");
  EXPECT_TRUE(ate.gating);
  EXPECT_EQ(ate.pairs, 10);
  EXPECT_NEAR(ate.p, 2.0 / 1024.0, 1e-12);
  EXPECT_EQ(ate.verdict, "worse");
  EXPECT_TRUE(r.any_gating_worse);
  EXPECT_EQ(row(r, "RPE 1 s [m]").verdict, "worse");  // judged on its own p, not gating
  EXPECT_FALSE(row(r, "RPE 1 s [m]").gating);
  // The ATE check already holds the ATE: no second row for it; a word (init.mode) has none.
  for (const auto& x : r.rows) {
    EXPECT_NE(x.figure, "ATE [m]");
    EXPECT_NE(x.figure, "init.mode");
  }
  EXPECT_NE(compareMarkdown(r, {}, "a", "b").find("**Worse**"), std::string::npos);
}

TEST(AbCompare, BetterOrUnchangedDoesNotFail) {
  const auto [a, b] = sides(0.7);
  const CompareResult better = compareRuns(a, b, {});
  EXPECT_EQ(row(better, "accuracy.ate_rmse_m").verdict, "better");
  EXPECT_FALSE(better.any_gating_worse);
  const auto [c, d] = sides(1.0);
  const CompareResult same = compareRuns(c, d, {});
  EXPECT_EQ(row(same, "accuracy.ate_rmse_m").verdict, "no significant change");
  EXPECT_DOUBLE_EQ(row(same, "accuracy.ate_rmse_m").p, 1.0);
  // A consistent but tiny change is ignored under a minimum effect.
  const auto [e, f] = sides(1.001);
  CompareOptions o;
  EXPECT_TRUE(compareRuns(e, f, o).any_gating_worse);
  o.min_effect = 0.01;
  EXPECT_FALSE(compareRuns(e, f, o).any_gating_worse);
}

TEST(AbCompare, PassVerdictByMcNemarAndHolmOverGatingFigures) {
  const auto [a, b] = sides(1.0, true);  // B fails 5 of 10 seeds, same ATE otherwise
  const CompareResult r = compareRuns(a, b, {});
  const CompareRow& pass = row(r, "passed");
  EXPECT_NEAR(pass.p, 2.0 / 32.0, 1e-12);  // 5 discordant pairs, all one way
  EXPECT_EQ(pass.verdict, "no significant change");  // 0.0625 is not below 0.05
  EXPECT_GE(pass.p_holm, pass.p);
  EXPECT_EQ(r.family, 2);  // the pass verdict and the ATE check
}

TEST(AbCompare, FiguresWithTheSameDifferencesAreOneTestAndTooFewSeedsAreSaid) {
  auto [a, b] = sides(1.3);
  for (auto* side : {&a, &b})
    for (auto& x : *side) {  // beats.* holds the same ATE as the accuracy check
      auto c = x.results["checks"][0];
      c["name"] = "beats.wheel_odometry";
      x.results["checks"].push_back(c);
    }
  const CompareResult r = compareRuns(a, b, {});
  EXPECT_EQ(r.family, 2);  // passed + one ATE test, not three tests
  EXPECT_NEAR(row(r, "beats.wheel_odometry").p_holm, 2 * 2.0 / 1024.0, 1e-12);
  EXPECT_FALSE(r.underpowered);
  // Three seeds: the smallest exact p is 1/4, nothing can reach 0.05.
  a.resize(3);
  b.resize(3);
  const CompareResult few = compareRuns(a, b, {});
  EXPECT_TRUE(few.underpowered);
  EXPECT_FALSE(few.any_gating_worse);
  EXPECT_NE(compareMarkdown(few, {}, "a", "b").find("Not measured"), std::string::npos);
}

TEST(AbCompare, UnpairedSeedsAreNotedAndNotGatingScenariosDoNotFail) {
  auto [a, b] = sides(1.5);
  b.pop_back();
  for (auto& x : a) x.results["gating"] = false;
  for (auto& x : b) x.results["gating"] = false;
  const CompareResult r = compareRuns(a, b, {});
  EXPECT_EQ(row(r, "accuracy.ate_rmse_m").pairs, 9);
  EXPECT_EQ(row(r, "accuracy.ate_rmse_m").verdict, "worse");
  EXPECT_FALSE(r.any_gating_worse);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("[10] only in A"), std::string::npos) << r.notes[0];
  a.push_back(a.back());
  EXPECT_THROW(compareRuns(a, b, {}), InputError);  // a seed twice on one side
}

TEST(AbCompare, AFailedCheckWithoutValueRanksWorst) {
  auto [a, b] = sides(1.0);
  for (auto* side : {&a, &b})
    for (auto& x : *side)
      x.results["checks"].push_back({{"name", "detect.x.latency_s"}, {"value", 0.2}, {"passed", true},
                                     {"status", "passed"}, {"better", "lower"}});
  for (auto& x : b) {  // B's detector never fires: no latency, and the check failed
    x.results["checks"].back()["value"] = nullptr;
    x.results["checks"].back()["status"] = "failed";
  }
  const CompareResult r = compareRuns(a, b, {});
  const CompareRow& lat = row(r, "detect.x.latency_s");
  EXPECT_EQ(lat.pairs, 10);
  EXPECT_EQ(lat.b_failed, 10);
  EXPECT_EQ(lat.verdict, "worse");
  EXPECT_NE(compareMarkdown(r, {}, "a", "b").find("(10 failed, no value)"), std::string::npos);
  // Not measured (no truth to grade against) stays out of the pairs.
  for (auto& x : b) x.results["checks"].back()["status"] = "not_measured";
  EXPECT_EQ(row(compareRuns(a, b, {}), "detect.x.latency_s").pairs, 0);
}

TEST(AbCompare, ReadsSuiteAndSweepOutputs) {
  const fs::path d = fs::temp_directory_path() / "gf_ab_compare_read";
  fs::remove_all(d);
  fs::create_directories(d / "suite");
  fs::create_directories(d / "sweep");
  fs::create_directories(d / "neither");
  nlohmann::json suite = {{"runs",
                           {{{"file", "scenarios/office3.yaml"}, {"exit_code", 0}, {"results", results(0.02, true)}},
                            {{"file", "scenarios/office3.yaml"}, {"run_dir", "runs/x/office3/seed12"}, {"exit_code", 2},
                             {"results", nullptr}}}}};
  suite["runs"][0]["results"]["seed"] = 11;
  std::ofstream(d / "suite" / "summary.json") << suite.dump();
  const auto s = readCompareRuns((d / "suite").string());
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].group, "office3");
  EXPECT_EQ(s[0].seed, 11);
  EXPECT_EQ(s[1].seed, 12);  // from the Monte-Carlo run folder: the crash still pairs up
  nlohmann::json sweep = nlohmann::json::array();
  for (int c = 0; c < 2; ++c)
    sweep.push_back({{"combination", c ? "x=2" : "x=1"}, {"combo_index", c}, {"seed", 3}, {"exit_code", 0},
                     {"results", results(0.01, true)}});
  std::ofstream(d / "sweep" / "sweep.json") << sweep.dump();
  const auto w = readCompareRuns((d / "sweep").string());
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].group, w[1].group);
  EXPECT_EQ(w[1].label, "office3 x=2");
  EXPECT_THROW(readCompareRuns((d / "neither").string()), InputError);
  std::ofstream(d / "sweep" / "sweep.json") << "[{\"seed\": 1}]";
  EXPECT_THROW(readCompareRuns((d / "sweep").string()), InputError);
}

}  // namespace
}  // namespace gf
