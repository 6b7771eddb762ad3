#include "scenarios/core/scenario.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "estimator/io/strict_yaml.hpp"

namespace gf {
namespace {

const char* kValid = R"(name: t1
world: flat
duration: 10
seed: 7
robot: {x: 1, y: 2, yaw_deg: 90}
route:
  waypoints:
    - {x: 3, y: 0, speed: 0.4, stop: 1}
  commands:
    - {start: 2, end: 4, v: 0, omega: 0.5}
sensors:
  camera: {width: 320, height: 240}
  imu: {rate_hz: 400}
faults:
  - {type: carpet_pull, start: 2, end: 3, speed: 0.3}
estimator:
  set: {use_wheel: false}
  baselines: [wheel_odometry]
checks:
  accuracy: {ate_rmse_max: 0.1}
  init: {mode: visual}
quick:
  duration: 5
  sensors: {camera: {width: 160}}
)";

class ScenarioFile : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    path_ = (std::filesystem::temp_directory_path() / ("gf_scenario_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml")).string();
    std::ofstream(path_) << text;
    return path_;
  }
  void TearDown() override { std::remove(path_.c_str()); }
  /// Loads and returns the InputError message ("" when it loaded).
  std::string error(const std::string& text, bool quick = false, const std::vector<std::string>& sets = {}) {
    try {
      loadScenario(write(text), quick, sets);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  std::string path_;
};

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST_F(ScenarioFile, LoadsEveryField) {
  const Scenario s = loadScenario(write(kValid));
  EXPECT_EQ(s.name, "t1");
  EXPECT_DOUBLE_EQ(s.sim.duration_s, 10);
  EXPECT_EQ(s.sim.seed, 7u);
  EXPECT_DOUBLE_EQ(s.sim.start.yaw_deg, 90);
  ASSERT_EQ(s.sim.route.waypoints.size(), 1u);
  EXPECT_DOUBLE_EQ(s.sim.route.waypoints[0].stop_s, 1);
  ASSERT_EQ(s.sim.route.commands.size(), 1u);
  EXPECT_DOUBLE_EQ(s.sim.route.commands[0].omega_radps, 0.5);
  EXPECT_EQ(s.sim.camera.width, 320);
  EXPECT_DOUBLE_EQ(s.sim.imu.rate_hz, 400);
  ASSERT_EQ(s.sim.faults.size(), 1u);
  EXPECT_DOUBLE_EQ(s.sim.faults[0].params.at("speed"), 0.3);
  ASSERT_EQ(s.estimator_overrides.size(), 1u);
  EXPECT_EQ(s.estimator_overrides[0], "use_wheel=false");
  EXPECT_DOUBLE_EQ(s.checks.accuracy.ate_rmse_max, 0.1);
  EXPECT_TRUE(std::filesystem::exists(s.sim.world_path));
}

TEST_F(ScenarioFile, QuickMergesOverTheFile) {
  const Scenario s = loadScenario(write(kValid), true);
  EXPECT_DOUBLE_EQ(s.sim.duration_s, 5);
  EXPECT_EQ(s.sim.camera.width, 160);
  EXPECT_EQ(s.sim.camera.height, 240);  // kept from the main section
}

TEST_F(ScenarioFile, SetOverridesAnyKey) {
  const Scenario s = loadScenario(write(kValid), false, {"checks.accuracy.ate_rmse_max=0.0001", "seed=9"});
  EXPECT_DOUBLE_EQ(s.checks.accuracy.ate_rmse_max, 0.0001);
  EXPECT_EQ(s.sim.seed, 9u);
}

TEST_F(ScenarioFile, EstimatorSetTakesNestedMapsAsDottedKeys) {
  // A --set path through estimator.set builds a nested map: it is the estimator's dotted key.
  const Scenario s = loadScenario(write(kValid), false, {"estimator.set.gnss.pose_coupling=true"});
  ASSERT_EQ(s.estimator_overrides.size(), 2u);
  EXPECT_EQ(s.estimator_overrides[0], "use_wheel=false");
  EXPECT_EQ(s.estimator_overrides[1], "gnss.pose_coupling=true");
  const std::string e = error(replaced(kValid, "set: {use_wheel: false}", "set: {gnss: {enable: [1, 2]}}"));
  EXPECT_NE(e.find("estimator.set.gnss.enable"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a scalar or a map"), std::string::npos) << e;
}

TEST_F(ScenarioFile, GnssMultipathKeysAreReadAndRangeChecked) {
  const Scenario s = loadScenario(write(kValid), false,
                                  {"sensors.gnss.multipath_sigma0_m=0.4", "sensors.gnss.multipath_corr_dist_m=0.8",
                                   "sensors.gnss.multipath_static_tau_s=120"});
  EXPECT_DOUBLE_EQ(s.sim.gnss.multipath_sigma0_m, 0.4);
  EXPECT_DOUBLE_EQ(s.sim.gnss.multipath_corr_dist_m, 0.8);
  EXPECT_DOUBLE_EQ(s.sim.gnss.multipath_static_tau_s, 120.0);
  EXPECT_DOUBLE_EQ(loadScenario(write(kValid)).sim.gnss.multipath_sigma0_m, 0.0);  // off by default
  const std::string e = error(kValid, false, {"sensors.gnss.multipath_corr_dist_m=0"});
  EXPECT_NE(e.find("sensors.gnss.multipath_corr_dist_m"), std::string::npos) << e;
}

TEST_F(ScenarioFile, VisualRejoinNamesAFaultTypeAndIsACheckAlone) {
  const std::string none = replaced(replaced(kValid, "  accuracy: {ate_rmse_max: 0.1}\n", ""), "  init: {mode: visual}\n", "");
  const Scenario s = loadScenario(write(replaced(none, "checks:\n", "checks:\n  visual_rejoin: {after: occlusion, within_s: 0.5}\n")));
  EXPECT_EQ(s.checks.visual_rejoin.after, "occlusion");
  EXPECT_DOUBLE_EQ(s.checks.visual_rejoin.within_s, 0.5);
  const std::string e = error(replaced(kValid, "checks:\n", "checks:\n  visual_rejoin: {after: eclipse}\n"));
  EXPECT_NE(e.find("checks.visual_rejoin.after"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a fault type"), std::string::npos) << e;
}

TEST_F(ScenarioFile, UnknownKeyNamesFileLineAndKey) {
  const std::string e = error(replaced(kValid, "  imu: {rate_hz: 400}", "  imu: {rate_hz: 400, bogus: 1}"));
  EXPECT_NE(e.find(path_ + ":13:"), std::string::npos) << e;  // the imu line
  EXPECT_NE(e.find("sensors.imu.bogus"), std::string::npos) << e;
}

TEST_F(ScenarioFile, WrongTypeSaysWhatWasExpected) {
  const std::string e = error(replaced(kValid, "duration: 10", "duration: ten"));
  EXPECT_NE(e.find(":3:"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
}

TEST_F(ScenarioFile, RejectsUnknownFaultType) {
  const std::string e = error(replaced(kValid, "type: carpet_pull", "type: gremlins"));
  EXPECT_NE(e.find("unknown fault type 'gremlins'"), std::string::npos) << e;
  EXPECT_NE(e.find("carpet_pull"), std::string::npos) << e;  // lists the valid ones
}

TEST_F(ScenarioFile, RejectsMissingWorld) {
  const std::string e = error(replaced(kValid, "world: flat", "world: atlantis"));
  EXPECT_NE(e.find("no world 'atlantis'"), std::string::npos) << e;
  EXPECT_NE(e.find(":2:"), std::string::npos) << e;
}

TEST_F(ScenarioFile, RejectsImpossibleTimeWindows) {
  EXPECT_NE(error(replaced(kValid, "start: 2, end: 3", "start: 3, end: 2")).find("start < end"), std::string::npos);
  EXPECT_NE(error(replaced(kValid, "start: 2, end: 3", "start: 2, end: 30")).find("duration"), std::string::npos);
  EXPECT_NE(error(replaced(kValid, "start: 2, end: 4", "start: -1, end: 4")).find("route.commands[0]"), std::string::npos);
}

TEST_F(ScenarioFile, RejectsAScenarioWithoutChecks) {
  const std::string e = error(replaced(replaced(kValid, "  accuracy: {ate_rmse_max: 0.1}\n", ""),
                                       "  init: {mode: visual}\n", ""));
  EXPECT_NE(e.find("at least one check"), std::string::npos) << e;
}

TEST_F(ScenarioFile, RejectsUnknownBaselineAndUnrunComparison) {
  EXPECT_NE(error(replaced(kValid, "baselines: [wheel_odometry]", "baselines: [magic]")).find("unknown baseline 'magic'"),
            std::string::npos);
  const std::string e = error(replaced(kValid, "  init: {mode: visual}", "  baselines: {must_beat: [eskf]}"));
  EXPECT_NE(e.find("'eskf' is not listed"), std::string::npos) << e;
  const std::string g = error(replaced(kValid, "  init: {mode: visual}", "  gnss: {drift_must_beat: [no_gnss]}"));
  EXPECT_NE(g.find("checks.gnss.drift_must_beat': 'no_gnss' is not listed"), std::string::npos) << g;
}

TEST_F(ScenarioFile, AGnssOrPeopleCheckAloneIsACheck) {
  const std::string none = replaced(replaced(kValid, "  accuracy: {ate_rmse_max: 0.1}\n", ""),
                                    "  init: {mode: visual}\n", "");
  const Scenario s = loadScenario(write(replaced(none, "checks:\n", "checks:\n  gnss: {nlos_rejected_min: 0.8}\n")));
  EXPECT_DOUBLE_EQ(s.checks.gnss.nlos_rejected_min, 0.8);
  const Scenario d = loadScenario(write(replaced(none, "checks:\n", "checks:\n  dynamic_features: {people_removed_min: 0.8}\n")));
  EXPECT_TRUE(d.checks.dynamic_features.enabled());
}

// Found by the scenario_yaml fuzzer: a list or map where a baseline name belongs made yaml-cpp's
// TypedBadConversion escape the loader; now an InputError naming the file, line and key.
TEST_F(ScenarioFile, NonScalarListItemsAreInputErrors) {
  std::string e = error(replaced(kValid, "baselines: [wheel_odometry]", "baselines: [wheel_odometry, [a]]"));
  EXPECT_NE(e.find(path_ + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("estimator.baselines': expected a list of names"), std::string::npos) << e;
  e = error(replaced(kValid, "  init: {mode: visual}", "  baselines: {must_beat: [{x: 1}]}"));
  EXPECT_NE(e.find("checks.baselines.must_beat': expected a list of strings"), std::string::npos) << e;
  const std::string input =
      std::string(GF_TEST_DATA_DIR) + "/tests/scenarios/core/fuzz_inputs/scenario_baseline_not_scalar.yaml";
  ASSERT_TRUE(std::filesystem::exists(input)) << input;
  for (const bool quick : {false, true}) {
    try {
      loadScenario(input, quick);
      ADD_FAILURE() << "expected gf::InputError";
    } catch (const InputError& err) {
      EXPECT_NE(std::string(err.what()).find(input + ":"), std::string::npos) << err.what();
    }
  }
}

TEST_F(ScenarioFile, NonGatingNeedsAReason) {
  const std::string e = error(replaced(kValid, "seed: 7", "seed: 7\ngating: false"));
  EXPECT_NE(e.find("gating_reason"), std::string::npos) << e;
}

TEST_F(ScenarioFile, YamlSyntaxErrorHasLine) {
  const std::string e = error("name: x\nworld: [flat\n");
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
  EXPECT_NE(e.find(path_ + ":"), std::string::npos) << e;
}

TEST_F(ScenarioFile, BadOverrideIsAnError) {
  EXPECT_NE(error(kValid, false, {"novalue"}).find("key.path=value"), std::string::npos);
  EXPECT_NE(error(kValid, false, {"checks.accuracy.nonsense=1"}).find("checks.accuracy.nonsense"), std::string::npos);
}

// The shipped catalogue: every scenario file loads, full and quick (a check naming an unrun
// baseline or an unknown key would otherwise surface only when CI runs that scenario).
TEST(ScenarioCatalogue, EveryShippedScenarioLoads) {
  setenv("GF_DATA_DIR", GF_TEST_DATA_DIR, 1);
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(GF_TEST_DATA_DIR) + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    for (bool quick : {false, true}) {
      try {
        const Scenario s = loadScenario(e.path().string(), quick);
        EXPECT_FALSE(s.name.empty()) << e.path();
      } catch (const std::exception& x) {
        ADD_FAILURE() << e.path() << (quick ? " (quick)" : "") << ": " << x.what();
      }
    }
    ++n;
  }
  EXPECT_GE(n, 15);
}

}  // namespace
}  // namespace gf
