// Walking-people evaluation (#7): mask matching, per-track / per-observation counting,
// the checks.dynamic_features section and its check results.
#include "scenarios/run/dynamic_eval.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "estimator/io/strict_yaml.hpp"

namespace gf {
namespace {

cv::Mat personMask() {  // 40x30 image, "person" in columns 10..14
  cv::Mat m(30, 40, CV_8UC1, cv::Scalar(0));
  m.colRange(10, 15).setTo(255);
  return m;
}

FeatureVerdict verdict(int id, TimeNs t, double u, int n_obs, bool judged, bool dynamic,
                       bool in_solve = false) {
  FeatureVerdict v;
  v.in_solve = in_solve;
  v.id = id;
  v.t_ns = t;
  v.u = u;
  v.v = 5;
  v.n_obs = n_obs;
  v.judged = judged;
  v.dynamic = dynamic;
  return v;
}

TEST(DynamicEval, OnMaskRoundsAndHonoursTheMargin) {
  const cv::Mat m = personMask();
  EXPECT_TRUE(onMask(m, 12.0, 5.0, 0));
  EXPECT_TRUE(onMask(m, 9.6, 5.0, 0));    // rounds to 10
  EXPECT_FALSE(onMask(m, 9.4, 5.0, 0));   // rounds to 9
  EXPECT_TRUE(onMask(m, 9.0, 5.0, 1));    // 1 px from the silhouette
  EXPECT_FALSE(onMask(m, 8.0, 5.0, 1));
  EXPECT_FALSE(onMask(m, 16.0, 5.0, 1));
  EXPECT_TRUE(onMask(m, 15.0, 5.0, 1));
  EXPECT_FALSE(onMask(m, -3.0, 5.0, 1));  // outside the image
  EXPECT_FALSE(onMask(m, 12.0, 40.0, 1));
  EXPECT_FALSE(onMask(cv::Mat(), 12.0, 5.0, 1));
}

TEST(DynamicEval, CountsPerTrackByMajorityAndRemovalAtAnyFrame) {
  const std::map<TimeNs, cv::Mat> masks{{1, personMask()}, {2, personMask()}, {3, personMask()}};
  DynamicFeatureCounter c(0, 3);
  // Track 1: on the person twice, off once, removed at frame 3. Track 2: static, kept.
  // Track 3: static (6..8 px from the person), wrongly removed. Track 4: on the person, dropped
  // before the solve (1 obs). Track 5: on the person, in a solve, never judged. Track 6: half
  // on -> boundary. Track 7: static, 2 observations but never in a solve (not initialised).
  c.add(1, {verdict(1, 1, 12, 1, false, false), verdict(2, 1, 30, 1, false, false),
            verdict(3, 1, 2, 1, false, false), verdict(4, 1, 11, 1, false, false),
            verdict(6, 1, 12, 1, false, false)}, masks);
  c.add(2, {verdict(1, 2, 13, 2, false, false), verdict(2, 2, 31, 2, false, false),
            verdict(3, 2, 3, 2, false, false), verdict(5, 2, 14, 1, false, false),
            verdict(6, 2, 20, 2, false, false), verdict(7, 2, 35, 2, false, false)}, masks);
  c.add(3, {verdict(1, 3, 20, 3, true, true), verdict(2, 3, 32, 3, true, false, true),
            verdict(3, 3, 4, 3, true, true), verdict(5, 3, 14, 2, false, false, true),
            verdict(6, 2, 20, 2, true, false, true)}, masks);  // 6: repeated observation, not recounted
  const nlohmann::json j = c.toJson();
  const auto& p = j["tracks"]["people"];
  const auto& s = j["tracks"]["static"];
  EXPECT_EQ(p["tracks"], 3);  // 1, 4, 5
  EXPECT_EQ(p["removed"], 1);
  EXPECT_EQ(p["in_solve"], 2);  // 1, 5
  EXPECT_EQ(p["judged"], 1);
  EXPECT_EQ(p["dropped_before_solve"], 1);
  EXPECT_EQ(s["tracks"], 3);  // 2, 3, 7
  EXPECT_EQ(s["removed"], 1);
  EXPECT_EQ(s["in_solve"], 2);  // 2, 3 (removed: it would have entered)
  EXPECT_EQ(s["dropped_before_solve"], 1);  // 7
  EXPECT_EQ(j["tracks"]["boundary"]["tracks"], 1);  // 6
  EXPECT_EQ(j["tracks"]["boundary"]["in_solve"], 1);
  EXPECT_DOUBLE_EQ(j["boundary_removed_share"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["people_removed_share"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["static_removed_share"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["people_removed_any_stage_share"].get<double>(), 2.0 / 3.0);
  EXPECT_EQ(j["band_px"], 3);
  EXPECT_DOUBLE_EQ(j["people_removed_of_judged_share"].get<double>(), 1.0);
  // Per observation: the judged observations of the frame processed (frame 3): track 1 at
  // u = 20 is off the mask then, so the person count has no judged observation.
  EXPECT_EQ(j["observations"]["people"]["judged"], 0);
  EXPECT_TRUE(j["observations"]["people"]["removed_share"].is_null());
  EXPECT_EQ(j["observations"]["static"]["judged"], 3);  // 1, 2, 3 (6 was not of frame 3)
  EXPECT_EQ(j["observations"]["static"]["removed"], 2);
  EXPECT_EQ(j["frames"], 3);
}

TEST(DynamicEval, ObservationsWithoutMaskAreNotGraded) {
  DynamicFeatureCounter c(1);
  c.add(5, {verdict(1, 5, 12, 3, true, true)}, {{4, personMask()}});
  const nlohmann::json j = c.toJson();
  EXPECT_EQ(j["observations_without_mask"], 1);
  EXPECT_EQ(j["tracks"]["people"]["tracks"], 0);
  EXPECT_TRUE(j["people_removed_share"].is_null());
}

TEST(DynamicEval, ChecksPassFailAndNull) {
  DynamicFeaturesCheck c;
  c.people_removed_min = 0.8;
  c.static_removed_max = 0.1;
  DynamicFigures m;
  m.people_removed_share = 0.85;
  m.static_removed_share = 0.2;
  m.people_removed = 17;
  m.people_in_solve = 20;
  m.static_removed = 2;
  m.static_in_solve = 10;
  std::vector<CheckResult> out;
  dynamicFeatureChecks(c, m, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].name, "dynamic_features.people_removed_share");
  EXPECT_TRUE(out[0].passed) << out[0].detail;
  EXPECT_NE(out[0].detail.find("17 of 20"), std::string::npos) << out[0].detail;
  EXPECT_FALSE(out[1].passed) << out[1].detail;
  m.people_removed_share.reset();
  out.clear();
  dynamicFeatureChecks(c, m, out);
  EXPECT_FALSE(out[0].passed);
  EXPECT_NE(out[0].detail.find("not measured"), std::string::npos) << out[0].detail;
  out.clear();
  dynamicFeatureChecks(c, std::nullopt, out);  // not evaluated at all
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FALSE(out[0].passed);
  EXPECT_FALSE(out[1].passed);
  out.clear();
  DynamicFigures blocked;
  blocked.error = "no walker masks";
  dynamicFeatureChecks(c, blocked, out);
  EXPECT_NE(out[0].detail.find("no walker masks"), std::string::npos) << out[0].detail;
}

const char* kScenario = R"(name: dyn
world: flat
duration: 10
route:
  waypoints:
    - {x: 3, y: 0}
checks:
  accuracy: {ate_rmse_max: 0.1}
  dynamic_features: DYN
)";

std::string loadError(const std::string& dyn, Scenario* out = nullptr) {
  std::string text = kScenario;
  text.replace(text.find("DYN"), 3, dyn);
  const std::string path = (std::filesystem::temp_directory_path() / "gf_dynamic_eval_test.yaml").string();
  std::ofstream(path) << text;
  try {
    const Scenario s = loadScenario(path);
    if (out) *out = s;
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DynamicEval, CheckSectionIsParsedStrictly) {
  Scenario s;
  EXPECT_EQ(loadError("{people_removed_min: 0.8, static_removed_max: 0.1}", &s), "");
  EXPECT_DOUBLE_EQ(s.checks.dynamic_features.people_removed_min, 0.8);
  EXPECT_DOUBLE_EQ(s.checks.dynamic_features.static_removed_max, 0.1);
  const std::string unknown = loadError("{people_removed_min: 0.8, bogus: 1}");
  EXPECT_NE(unknown.find(":9:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("checks.dynamic_features.bogus"), std::string::npos) << unknown;
  EXPECT_NE(loadError("{people_removed_min: 1.5}").find("people_removed_min"), std::string::npos);
  EXPECT_NE(loadError("{}").find("expected people_removed_min"), std::string::npos);
  EXPECT_NE(loadError("0.8").find("dynamic_features"), std::string::npos);
}

}  // namespace
}  // namespace gf
