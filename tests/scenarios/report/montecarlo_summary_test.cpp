// Monte-Carlo summary (scenarios/report/montecarlo_summary.hpp): pass rate, invalid runs and
// mean ± std of check values over seeds.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "scenarios/report/montecarlo_summary.hpp"

namespace gf {
namespace {

SeededEntry run(int seed, double ate, bool passed, bool valid = true) {
  SeededEntry e;
  e.seed = seed;
  e.run.file = "scenarios/office3.yaml";
  e.run.results = {{"scenario", "office3"}, {"gating", true}, {"passed", passed},
                   {"validity", {{"measured", true}, {"valid", valid}}},
                   {"checks", {{{"name", "accuracy.ate_rmse_m"}, {"value", ate}, {"passed", ate <= 0.1}},
                               {{"name", "coverage"}, {"value", nullptr}, {"passed", false}}}},
                   {"metrics", {{"ate_by_alignment", {{"posyaw", {{"ate_rmse_m", ate}}}, {"se3", {{"ate_rmse_m", ate / 2}}}}},
                                {"coverage", {{"share", 1.0}}}}}};
  return e;
}

TEST(MonteCarlo, SpreadIsSampleStd) {
  const Spread s = spreadOf({1, 2, 3, std::nan("")});
  EXPECT_EQ(s.count, 3);
  EXPECT_DOUBLE_EQ(s.mean, 2);
  EXPECT_DOUBLE_EQ(s.std, 1);
  EXPECT_DOUBLE_EQ(s.min, 1);
  EXPECT_DOUBLE_EQ(s.max, 3);
  EXPECT_EQ(formatSpread(spreadOf({})), "—");
}

TEST(MonteCarlo, PerScenarioPassRateAndCheckSpread) {
  const std::vector<SeededEntry> runs = {run(3, 0.02, true), run(4, 0.04, true), run(5, 0.3, false),
                                         run(6, 0.03, false, false)};
  const nlohmann::json j = monteCarloJson(runs, true);
  ASSERT_EQ(j["scenarios"].size(), 1u);
  const auto& s = j["scenarios"][0];
  EXPECT_EQ(s["runs"], 4);
  EXPECT_EQ(s["passed"], 2);
  EXPECT_EQ(s["invalid"], 1);
  EXPECT_DOUBLE_EQ(s["pass_rate"].get<double>(), 0.5);
  EXPECT_EQ(s["seeds"], nlohmann::json({3, 4, 5, 6}));
  const auto& ate = s["checks"][0];
  EXPECT_EQ(ate["name"], "accuracy.ate_rmse_m");
  EXPECT_NEAR(ate["mean"].get<double>(), 0.0975, 1e-12);
  EXPECT_EQ(ate["passes"], 3);
  EXPECT_EQ(s["checks"][1]["count"], 0);  // coverage never measured: no mean, said in the table

  const std::string dir = testing::TempDir() + "/montecarlo_test";
  std::filesystem::create_directories(dir);
  writeMonteCarloSummary(dir, runs, true, "groundfusion suite scenarios --seeds 4 --quick");
  std::ifstream in(dir + "/montecarlo.md");
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("| office3 | yes | 4 | 2 | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| coverage | no number |"), std::string::npos) << md;
  EXPECT_NE(md.find("--seeds 4"), std::string::npos);
}

}  // namespace
}  // namespace gf
