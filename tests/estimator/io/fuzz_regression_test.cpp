// Regression tests for inputs found by the libFuzzer targets (fuzz/, tools/fuzz.sh). Each
// committed input under tests/estimator/io/fuzz_inputs/ once crashed a reader (uncaught
// exception or undefined behaviour); now it must be rejected with gf::InputError naming the
// file, the line and what was expected.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "estimator/gnss/rinex_nav.hpp"
#include "estimator/gnss/rinex_obs.hpp"
#include "estimator/io/strict_yaml.hpp"
#include "estimator/types/calibration.hpp"

namespace gf {
namespace {

std::string inputPath(const std::string& name) {
  return std::string(GF_TEST_DATA_DIR "/tests/estimator/io/fuzz_inputs/") + name;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs `f`; expects an InputError whose message holds every one of `parts`.
void expectInputError(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "expected gf::InputError";
  } catch (const InputError& e) {
    for (const auto& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
}

// yaml-cpp's TypedBadConversion escaped loadCalibration for a non-number in camera.coefficients.
TEST(FuzzRegression, CalibrationNonNumberCoefficient) {
  const std::string path = inputPath("calibration_binary_coefficients.yaml");
  ASSERT_FALSE(readAll(path).empty());
  expectInputError([&] { (void)loadCalibration(path); },
                   {path + ":13: ", "camera.coefficients", "expected a number"});
}

// A sequence used as a map key made yaml-cpp's TypedBadConversion escape the scenario loader
// (key.as<std::string>() while merging the quick: section); every YAML file read through
// loadYamlFile (scenarios, estimator options, calibration) now rejects non-scalar keys.
TEST(FuzzRegression, YamlNonScalarKey) {
  const std::string path = inputPath("scenario_sequence_key.yaml");
  ASSERT_FALSE(readAll(path).empty());
  expectInputError([&] { (void)loadYamlFile(path); }, {path + ":29: ", "expected a string key"});
  YAML::Node root = YAML::Load("a: 1");
  expectInputError([&] { applyOverride(root, "a={[1, 2]: 3}"); },
                   {"--set 'a={[1, 2]: 3}'", "expected a string key"});
}

// An epoch in year 4042 overflowed t_ns (int64 nanoseconds): undefined behaviour in toNs().
TEST(FuzzRegression, RinexObsEpochYearOutOfRange) {
  std::istringstream in(readAll(inputPath("rinex_obs_year_4042.obs")));
  expectInputError([&] { (void)gnss::readRinexObs(in, "year4042.obs"); },
                   {"year4042.obs:33: ", "malformed epoch line", "year 1980-2200"});
  EXPECT_FALSE(::testing::Test::HasFailure());
}

// A GPS week of 2.149e14 was cast to int: undefined behaviour in toKepler().
TEST(FuzzRegression, RinexNavOrbitValueOutOfRange) {
  std::istringstream in(readAll(inputPath("rinex_nav_huge_week.nav")));
  expectInputError([&] { (void)gnss::readRinexNav(in, "week.nav"); },
                   {"week.nav:16: ", "out of range", "|value| <= 1e9"});
  EXPECT_FALSE(::testing::Test::HasFailure());
}

// Non-finite numbers (strtod accepts "nan" and "inf") are rejected in every RINEX field.
TEST(FuzzRegression, RinexRejectsNonFiniteNumbers) {
  std::string nav = readAll(GF_TEST_DATA_DIR "/fuzz/corpus/rinex_nav/sept_v304.nav");
  ASSERT_FALSE(nav.empty());
  const std::size_t at = nav.find(".214900000000D+04");
  ASSERT_NE(at, std::string::npos);
  nav.replace(at, 17, "              nan");
  std::istringstream in(nav);
  expectInputError([&] { (void)gnss::readRinexNav(in, "nan.nav"); },
                   {"nan.nav:16: ", "expected a finite number"});
}

}  // namespace
}  // namespace gf
