#include "scenarios/report/timeline_plot.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace gf {
namespace {
namespace fs = std::filesystem;

void writeRun(const fs::path& dir, bool with_events) {
  fs::create_directories(dir);
  std::ofstream gt(dir / "groundtruth.tum"), est(dir / "trajectory.tum");
  for (int i = 0; i < 50; ++i) {
    const double t = 0.1 * i;
    gt << fmt::format("{:.3f} {:.3f} 0 0 0 0 0 1\n", t, 0.3 * t);
    est << fmt::format("{:.3f} {:.3f} {:.4f} 0 0 0 0 1\n", t, 0.3 * t, 0.01 * std::sin(t));
  }
  std::ofstream(dir / "faults.jsonl") << R"({"type":"carpet_pull","start":1.0,"end":3.0})" "\n";
  if (with_events)
    std::ofstream(dir / "events.jsonl")
        << R"({"t":0.5,"type":"initialized","mode":"visual"})" "\n"
        << R"({"t":1.2,"type":"wheel_anomaly","value":0.02,"threshold":0.015})" "\n"
        << R"({"t":1.2,"type":"motion","glrt":3.0,"wheel_m":0.0,"parallax_px":2.0,"stationary":false})" "\n"
        << R"({"t":1.2,"type":"features","tracked":80,"new":5,"rejected_dynamic":2})" "\n";
}

bool havePython() {
  return fs::exists("/usr/bin/python3") &&
         std::system("/usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1") == 0;
}

TEST(TimelinePlot, DrawsTheFigureForARunFolder) {
  if (!havePython()) GTEST_SKIP() << "needs /usr/bin/python3 with matplotlib and numpy (Debian packages)";
  setenv("GF_DATA_DIR", GF_TEST_DATA_DIR, 1);
  const fs::path dir = fs::temp_directory_path() / "gf_timeline_test";
  fs::remove_all(dir);
  writeRun(dir, true);
  EXPECT_TRUE(writeTimelinePlot(dir.string(), "se3", "test run"));
  EXPECT_GT(fs::file_size(dir / "plots" / "timeline.png"), 10000u);
  EXPECT_FALSE(fs::exists(dir / "plots" / "timeline.log"));  // removed on success
  fs::remove_all(dir);
}

TEST(TimelinePlot, AFolderWithoutEventsGivesNoFigureAndALog) {
  if (!havePython()) GTEST_SKIP() << "needs /usr/bin/python3 with matplotlib and numpy (Debian packages)";
  setenv("GF_DATA_DIR", GF_TEST_DATA_DIR, 1);
  const fs::path dir = fs::temp_directory_path() / "gf_timeline_test_bad";
  fs::remove_all(dir);
  writeRun(dir, false);
  EXPECT_FALSE(writeTimelinePlot(dir.string(), "se3", "bad"));
  EXPECT_FALSE(fs::exists(dir / "plots" / "timeline.png"));
  std::ifstream log(dir / "plots" / "timeline.log");
  std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("missing events.jsonl"), std::string::npos) << text;
  fs::remove_all(dir);
}

TEST(TimelinePlot, CanBeSwitchedOff) {
  setenv("GF_NO_TIMELINE_PLOT", "1", 1);
  EXPECT_FALSE(writeTimelinePlot("/nonexistent", "se3", "x"));
  unsetenv("GF_NO_TIMELINE_PLOT");
}

}  // namespace
}  // namespace gf
