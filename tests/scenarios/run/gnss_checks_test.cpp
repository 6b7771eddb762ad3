// checks.gnss: strict parsing (scenario_sections.cpp) and evaluation (checks.cpp).
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "estimator/io/strict_yaml.hpp"
#include "scenarios/run/checks.hpp"
#include "tests/scenarios/run/own_checks.hpp"

namespace gf {
namespace {

const char* kScenario = R"(name: g1
world: flat
duration: 10
route:
  waypoints:
    - {x: 3, y: 0}
estimator:
  baselines: [spp, no_gnss]
checks:
  accuracy: {enu_rmse_max: 1.0}
  gnss: {lowspeed_gated_min: 0.95, nlos_rejected_min: 0.8, enu_must_beat: [spp], drift_must_beat: [no_gnss]}
)";

std::string writeTemp(const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("gf_gnss_checks_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

TEST(GnssChecks, ParsesTheGnssSection) {
  const std::string path = writeTemp(kScenario);
  const Scenario s = loadScenario(path);
  std::remove(path.c_str());
  EXPECT_DOUBLE_EQ(s.checks.gnss.lowspeed_gated_min, 0.95);
  EXPECT_DOUBLE_EQ(s.checks.gnss.nlos_rejected_min, 0.8);
  EXPECT_DOUBLE_EQ(s.checks.gnss.lowspeed_mps, 0.3);  // default
  EXPECT_LT(s.checks.gnss.fast_gated_max, 0);         // not checked
  ASSERT_EQ(s.checks.gnss.drift_must_beat.size(), 1u);
  EXPECT_EQ(s.checks.gnss.drift_must_beat[0], "no_gnss");
  EXPECT_EQ(s.checks.gnss.enu_must_beat, std::vector<std::string>{"spp"});
}

TEST(GnssChecks, UnknownKeyAndOutOfRangeAreFileLineErrors) {
  std::string text = kScenario;
  const std::string bad = text.replace(text.find("nlos_rejected_min"), 17, "nlos_reject_min");
  const std::string path = writeTemp(bad);
  try {
    loadScenario(path);
    ADD_FAILURE() << "unknown key accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path + ":11:"), std::string::npos) << m;
    EXPECT_NE(m.find("checks.gnss.nlos_reject_min"), std::string::npos) << m;
  }
  std::string text2 = kScenario;
  std::ofstream(path) << text2.replace(text2.find("0.95"), 4, "1.5");
  EXPECT_THROW(loadScenario(path), InputError);  // a share above 1
  std::remove(path.c_str());
}

RunMetrics gnssFigures(Measured gated, Measured nlos) {
  RunMetrics m = test::withEnu(0.8);
  GnssFigures& g = m.gnss.emplace();
  g.lowspeed.lowspeed_gated_share = gated;
  g.lowspeed.slow_gated = 19;
  g.lowspeed.slow_epochs = 20;
  g.nlos.nlos_rejected_share = nlos;
  g.nlos.rejected = 7;
  g.nlos.sat_epochs = 10;
  g.enu_drift.estimator = 0.5;
  g.enu_drift.baselines["no_gnss"] = 0.7;
  return m;
}

TEST(GnssChecks, SharesAndComparisonsPassAndFail) {
  Checks c;
  c.gnss.lowspeed_gated_min = 0.95;
  c.gnss.nlos_rejected_min = 0.8;
  c.gnss.enu_must_beat = {"spp"};
  c.gnss.drift_must_beat = {"no_gnss"};
  const BaselineTable base = {{"spp", test::baseline(std::nullopt, 4.0)}};
  const auto r = test::ownChecks(c, gnssFigures(0.95, 0.7), base);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].name, "gnss.lowspeed_gated_share");
  EXPECT_TRUE(r[0].passed);
  EXPECT_NE(r[0].detail.find("19 of 20"), std::string::npos) << r[0].detail;
  EXPECT_EQ(r[1].name, "gnss.nlos_rejected_share");
  EXPECT_FALSE(r[1].passed);  // 0.7 < 0.8
  EXPECT_EQ(r[2].name, "gnss.enu_beats.spp");
  EXPECT_TRUE(r[2].passed);
  EXPECT_EQ(r[3].name, "gnss.drift_beats.no_gnss");
  EXPECT_TRUE(r[3].passed);
  EXPECT_DOUBLE_EQ(r[3].bound.get<double>(), 0.7);
  auto worse = gnssFigures(0.9, 0.9);
  worse.gnss->enu_drift.estimator = 0.8;
  const auto w = test::ownChecks(c, worse);
  EXPECT_FALSE(w[0].passed);  // 0.9 < 0.95
  EXPECT_TRUE(w[1].passed);
  EXPECT_FALSE(w[2].passed);  // spp did not run
  EXPECT_NE(w[2].detail.find("spp"), std::string::npos);
  EXPECT_FALSE(w[3].passed);  // 0.8 >= 0.7
}

TEST(GnssChecks, FastGatedShareIsAnUpperBound) {
  Checks c;
  c.gnss.fast_gated_max = 0.05;
  RunMetrics m;
  GnssFigures& g = m.gnss.emplace();
  g.lowspeed.fast_gated_share = 0.1;
  g.lowspeed.fast_gated = 2;
  g.lowspeed.fast_epochs = 20;
  const auto r = test::ownChecks(c, m);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].passed);
  EXPECT_NE(r[0].detail.find("2 of 20 faster epochs"), std::string::npos) << r[0].detail;
  g.lowspeed.fast_gated_share = 0.0;
  EXPECT_TRUE(test::ownChecks(c, m)[0].passed);
}

TEST(GnssChecks, EnuMustBeatUsesAVariantsEnuTrajectory) {
  Checks c;
  c.gnss.enu_must_beat = {"no_lowspeed_gating"};
  // The variant's own entry holds its local trajectory (ENU meaningless); "<name>_enu" its ENU one.
  const BaselineTable base = {{"no_lowspeed_gating", test::baseline(0.1, 50.0)},
                              {"no_lowspeed_gating_enu", test::baseline(std::nullopt, 0.7)}};
  const auto r = test::ownChecks(c, test::withEnu(0.8), base);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].name, "gnss.enu_beats.no_lowspeed_gating");
  EXPECT_FALSE(r[0].passed);  // 0.8 >= 0.7
  EXPECT_DOUBLE_EQ(r[0].bound.get<double>(), 0.7);
}

TEST(GnssChecks, NotMeasurableFailsWithDetail) {
  Checks c;
  c.gnss.lowspeed_gated_min = 0.95;
  c.gnss.nlos_rejected_min = 0.8;
  c.gnss.drift_must_beat = {"no_gnss"};
  RunMetrics m = gnssFigures(std::nullopt, std::nullopt);
  m.gnss->nlos.error = "no GNSS truth log";
  m.gnss->enu_drift.estimator.reset();
  const auto r = test::ownChecks(c, m);
  ASSERT_EQ(r.size(), 3u);
  for (const auto& x : r) EXPECT_FALSE(x.passed) << x.name;
  EXPECT_NE(r[0].detail.find("not measurable"), std::string::npos) << r[0].detail;
  EXPECT_NE(r[1].detail.find("no GNSS truth log"), std::string::npos) << r[1].detail;
  const auto none = test::ownChecks(c, test::withAte(0.1));  // GNSS off
  ASSERT_EQ(none.size(), 3u);
  EXPECT_FALSE(none[0].passed);
  EXPECT_NE(none[0].detail.find("GNSS off"), std::string::npos) << none[0].detail;
}

TEST(GnssChecks, GrowthWindowIsParsedAndCompared) {
  std::string text = kScenario;
  text.replace(text.find("drift_must_beat: [no_gnss]"), 26, "growth_window_s: [2, 8], growth_must_beat: [no_gnss]");
  const std::string path = writeTemp(text);
  const Scenario s = loadScenario(path);
  EXPECT_DOUBLE_EQ(s.checks.gnss.growth_t0_s, 2.0);
  EXPECT_DOUBLE_EQ(s.checks.gnss.growth_t1_s, 8.0);
  ASSERT_EQ(s.checks.gnss.growth_must_beat.size(), 1u);
  std::string bad = kScenario;
  std::ofstream(path) << bad.replace(bad.find("drift_must_beat: [no_gnss]"), 26, "growth_window_s: [8, 2]");
  EXPECT_THROW(loadScenario(path), InputError);  // t1 <= t0
  std::string lone = kScenario;
  std::ofstream(path) << lone.replace(lone.find("drift_must_beat: [no_gnss]"), 26, "growth_must_beat: [no_gnss]");
  EXPECT_THROW(loadScenario(path), InputError);  // no window
  std::remove(path.c_str());
  Checks c;
  c.gnss.growth_t0_s = 2;
  c.gnss.growth_t1_s = 8;
  c.gnss.growth_must_beat = {"no_gnss"};
  RunMetrics m;
  CompareFigures& growth = m.gnss.emplace().growth.emplace();
  growth.estimator = 1.2;
  growth.baselines["no_gnss"] = 2.2;
  auto r = test::ownChecks(c, m);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].name, "gnss.growth_beats.no_gnss");
  EXPECT_TRUE(r[0].passed) << r[0].detail;
  growth.estimator = 2.5;
  EXPECT_FALSE(test::ownChecks(c, m)[0].passed);
}

}  // namespace
}  // namespace gf
