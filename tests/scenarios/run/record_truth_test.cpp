// record/run write the sim truth files next to the data (docs/dataset-format.md).
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "estimator/io/strict_yaml.hpp"

#include "scenarios/run/runner.hpp"
#include "scenarios/run/sim_truth.hpp"

namespace gf {
namespace {
namespace fs = std::filesystem;

// 1.5 s drive with a wheel noise burst from 0.6 s, tiny camera: wheel_invalid from 0.6 s.
Scenario tinyScenario() {
  const std::string path = ::testing::TempDir() + "/record_truth.yaml";
  std::ofstream(path) << R"(name: record_truth
description: tiny
world: office
duration: 1.5
seed: 3
robot: {x: 0, y: 0, yaw_deg: 0}
route:
  commands: [{start: 0, end: 0.3, v: 0.0, omega: 0.0}, {start: 0.3, end: 1.5, v: 0.5, omega: 0.0}]
faults:
  - {type: wheel_noise_burst, start: 0.6, end: 1.5, v_std: 0.2}
sensors:
  camera: {width: 160, height: 120, rate_hz: 10}
checks:
  accuracy: {ate_rmse_max: 1.0}
)";
  return loadScenario(path);
}

int lineCount(const fs::path& p) {
  std::ifstream in(p);
  int n = 0;
  for (std::string l; std::getline(in, l);) n += !l.empty();
  return n;
}

TEST(RecordTruth, DatasetCarriesTruthLabelsAndFaultParams) {
  const Scenario s = tinyScenario();
  const fs::path dir = fs::path(::testing::TempDir()) / "record_truth_ds";
  fs::remove_all(dir);
  auto source = makeSimSource(s.sim);
  recordDataset(s, *source, dir.string(), false, true);
  for (const char* f : {"groundtruth.tum", "groundtruth_cam.tum", "groundtruth_imu.tum",
                        "wheel_truth.csv", "labels.csv", "faults.jsonl", "dataset.json"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_EQ(lineCount(dir / "groundtruth_cam.tum"), lineCount(dir / "groundtruth.tum"));
  std::ifstream faults(dir / "faults.jsonl");
  std::string line;
  std::getline(faults, line);
  EXPECT_NE(line.find("\"params\":{\"v_std\":0.2}"), std::string::npos) << line;
  EXPECT_NE(line.find("wheel odometry invalid"), std::string::npos) << line;
  const auto labels = readFrameLabels((dir / "labels.csv").string());
  ASSERT_GE(labels.size(), 10u);  // 10 Hz for 1.5 s
  int invalid = 0;
  for (const auto& l : labels) {
    if (l.t >= 0.6 && l.t < 1.5) {  // the window is [start, end)
      EXPECT_TRUE(l.wheel_invalid) << l.t;
    }
    if (l.t < 0.3) {
      EXPECT_FALSE(l.wheel_invalid) << l.t;  // standing still
    }
    invalid += l.wheel_invalid;
  }
  EXPECT_GE(invalid, 9);
  // The segment column is filled for every frame when segmentation is on.
  EXPECT_EQ(fs::exists(dir / "segment"), true);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "segment"), fs::directory_iterator()),
            static_cast<long>(labels.size()));
  // A recorded source hands the labels to replays.
  EXPECT_EQ(makeDatasetSource(dir.string())->labelsPath(), (dir / "labels.csv").string());
}

TEST(RecordTruth, SegmentNeedsTheSimulator) {
  const Scenario s = tinyScenario();
  const fs::path dir = fs::path(::testing::TempDir()) / "record_truth_ds2";
  fs::remove_all(dir);
  auto live = makeSimSource(s.sim);
  recordDataset(s, *live, dir.string(), false, false);
  EXPECT_FALSE(fs::exists(dir / "segment"));
  auto replay = makeDatasetSource(dir.string());
  EXPECT_EQ(replay->simulator(), nullptr);
  EXPECT_THROW(recordDataset(s, *replay, dir.string() + "_copy", false, true), InputError);
}

TEST(RecordTruth, RunFolderCarriesTruthAndGradesLabelDetections) {
  tinyScenario();  // writes the file
  const Scenario s = loadScenario(::testing::TempDir() + "/record_truth.yaml", false,
                            {"checks.detections=[{truth: wheel_invalid, event: wheel_anomaly}]",
                             "checks.grade_from_s=0"});  // a 1.5 s run: grade every frame
  RunOptions opts;
  opts.out_dir = (fs::path(::testing::TempDir()) / "record_truth_run").string();
  fs::remove_all(opts.out_dir);
  opts.baselines = false;
  opts.plots = false;
  auto source = makeSimSource(s.sim);
  const RunOutput out = runScenario(s, *source, opts);
  for (const char* f : {"groundtruth_cam.tum", "groundtruth_imu.tum", "labels.csv", "faults.jsonl"})
    EXPECT_TRUE(fs::exists(fs::path(opts.out_dir) / f)) << f;
  EXPECT_FALSE(fs::exists(fs::path(opts.out_dir) / "wheel_truth.csv"));
  const auto& d = out.results["metrics"]["detections"]["wheel_invalid->wheel_anomaly"];
  ASSERT_TRUE(d.is_object()) << out.results.dump();
  const auto labels = readFrameLabels(opts.out_dir + "/labels.csv");
  EXPECT_GT(d["truth_frames"].get<int>(), 0);
  int invalid = 0;
  for (const auto& l : labels) invalid += l.wheel_invalid;
  EXPECT_EQ(d["truth_frames"].get<int>(), invalid);  // every camera frame is graded
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A plain run streams the sim truth (the simulator forgets it); with --record the whole
// history is kept. Both must write the same truth files into the run folder.
TEST(RecordTruth, StreamedRunTruthEqualsTheWholeHistoryFiles) {
  const Scenario s = tinyScenario();
  RunOptions opts;
  opts.baselines = false;
  opts.plots = false;
  const fs::path base = fs::path(::testing::TempDir()) / "record_truth_stream";
  fs::remove_all(base);
  opts.out_dir = (base / "streamed").string();
  auto a = makeSimSource(s.sim);
  runScenario(s, *a, opts);
  EXPECT_TRUE(a->simulator()->truth().empty());  // streamed out, nothing kept
  opts.out_dir = (base / "history").string();
  opts.record_dir = (base / "dataset").string();
  auto b = makeSimSource(s.sim);
  runScenario(s, *b, opts);
  EXPECT_GT(b->simulator()->truth().size(), 1000u);  // 1.5 s at 1 kHz kept for the dataset
  for (const char* f : {"groundtruth.tum", "groundtruth_cam.tum", "groundtruth_imu.tum",
                        "labels.csv", "faults.jsonl", "trajectory.tum"}) {
    const std::string x = slurp(base / "streamed" / f);
    EXPECT_GT(x.size(), 50u) << f;
    EXPECT_EQ(x, slurp(base / "history" / f)) << f;
  }
}

// Regression: a robot suspended from t = 0 with its wheels driven made the stationary
// initializer drop the "transient" frames with an index that shifted under the loop (segfault).
TEST(RecordTruth, SuspendedFromTheStartInitializesWithoutCrashing) {
  tinyScenario();  // writes the file
  const Scenario s = loadScenario(::testing::TempDir() + "/record_truth.yaml", false,
                                  {"faults=[{type: suspension, start: 0, end: 1.5}]", "duration=3",
                                   "route.commands=[{start: 0, end: 3, v: 0.5, omega: 0.0}]"});
  RunOptions opts;
  opts.out_dir = (fs::path(::testing::TempDir()) / "record_truth_suspended").string();
  fs::remove_all(opts.out_dir);
  opts.baselines = false;
  opts.plots = false;
  auto source = makeSimSource(s.sim);
  const RunOutput out = runScenario(s, *source, opts);
  EXPECT_TRUE(out.results.contains("metrics")) << out.results.dump();
  EXPECT_GT(lineCount(fs::path(opts.out_dir) / "trajectory.tum"), 5);
}

}  // namespace
}  // namespace gf
