#include "estimator/backend/estimator_options.hpp"

#include <fstream>

#include <gtest/gtest.h>

#include "estimator/io/strict_yaml.hpp"

namespace gf {
namespace {

const std::string kDefaults = std::string(GF_TEST_DATA_DIR) + "/assets/config/estimator.yaml";

TEST(EstimatorOptions, DefaultFileMatchesPaperValues) {
  const EstimatorOptions o = loadEstimatorOptions(kDefaults);
  EXPECT_EQ(o.window_size, 10);
  EXPECT_EQ(o.tracker.max_features, 150);
  EXPECT_EQ(o.tracker.min_distance_px, 30);
  EXPECT_DOUBLE_EQ(o.tracker.flow_back_max_px, 0.5);
  EXPECT_DOUBLE_EQ(o.tracker.ransac_px, 1.0);
  EXPECT_DOUBLE_EQ(o.keyframe_parallax_px, 10.0);
  EXPECT_EQ(o.trust_region, "dogleg");
  EXPECT_EQ(o.linear_solver, "DENSE_SCHUR");
  EXPECT_EQ(o.max_iterations, 8);
  // The paper's 40 ms budget is the struct default (deployment); the testbed file disables the
  // wall-clock budget so that results do not depend on machine load.
  EXPECT_DOUBLE_EQ(EstimatorOptions{}.max_solver_time_s, 0.04);
  EXPECT_GE(o.max_solver_time_s, 1.0);
  EXPECT_DOUBLE_EQ(o.huber, 1.0);
  EXPECT_TRUE(o.use_wheel && o.use_depth && o.use_planar);
  EXPECT_FALSE(o.imu_gyro_for_wheel);  // measured worse on office3: see estimator.yaml
}

TEST(EstimatorOptions, OverridesApplyBeforeParsing) {
  const EstimatorOptions o =
      loadEstimatorOptions(kDefaults, {"use_wheel=false", "window_size=7", "tracker.max_features=80"});
  EXPECT_FALSE(o.use_wheel);
  EXPECT_EQ(o.window_size, 7);
  EXPECT_EQ(o.tracker.max_features, 80);
}

TEST(EstimatorOptions, UnknownKeyAndBadValueAreErrors) {
  EXPECT_THROW(loadEstimatorOptions(kDefaults, {"no_such_key=1"}), InputError);
  EXPECT_THROW(loadEstimatorOptions(kDefaults, {"window_size=abc"}), InputError);
  EXPECT_THROW(loadEstimatorOptions(kDefaults, {"window_size=1"}), InputError);
  EXPECT_THROW(loadEstimatorOptions(kDefaults, {"trust_region=newton"}), InputError);
  try {
    loadEstimatorOptions(kDefaults, {"tracker.bogus=3"});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bogus"), std::string::npos);
  }
}

TEST(EstimatorOptions, JsonRoundTripsEveryMember) {
  EstimatorOptions o;
  o.max_landmarks = 99;
  o.use_planar = false;
  const nlohmann::json j = toJson(o);
  EXPECT_EQ(j["max_landmarks"], 99);
  EXPECT_EQ(j["use_planar"], false);
  EXPECT_EQ(j["tracker"]["max_features"], 150);
  // The dump is itself a valid options file.
  const std::string path = ::testing::TempDir() + "/est_opts.yaml";
  {
    std::ofstream f(path);
    f << j.dump(2);  // JSON is YAML
  }
  const EstimatorOptions back = loadEstimatorOptions(path);
  EXPECT_EQ(back.max_landmarks, 99);
  EXPECT_FALSE(back.use_planar);
  EXPECT_EQ(toJson(back), j);
}

}  // namespace
}  // namespace gf
