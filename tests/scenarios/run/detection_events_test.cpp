// Event-level detection grading, minimum truth durations, the grading start and the frames
// before initialization (scenarios/run/detection.hpp).
#include <gtest/gtest.h>

#include "scenarios/run/checks.hpp"
#include "tests/scenarios/run/own_checks.hpp"
#include "scenarios/run/detection.hpp"

namespace gf {
namespace {

std::vector<double> frames10Hz(double t1) {
  std::vector<double> f;
  for (int i = 0; i * 0.1 < t1 - 1e-9; ++i) f.push_back(0.1 * i);
  return f;
}

Event at(double t, const std::string& type) { return Event{toNs(t), type, {}}; }

DetectionSpec stationarySpec() {
  DetectionSpec s;
  s.truth = "stationary";
  s.event = "stationary";
  return s;
}

TEST(DetectionEvents, PerEventRecallLatencyAndFalseEvents) {
  const auto frames = frames10Hz(30);
  // Truth: still in [2, 6) and [10, 12); the estimator flags [2.5, 6) and a stray [20, 21).
  const std::vector<std::pair<double, double>> truth = {{2, 6}, {10, 12}};
  const std::vector<Event> ev = {at(2.45, "stationary_start"), at(5.95, "stationary_end"),
                                 at(19.95, "stationary_start"), at(20.95, "stationary_end")};
  const DetectionResult r = gradeDetection(stationarySpec(), frames, ev, truth, {0.0, 0.0});
  EXPECT_EQ(r.events, 2);
  EXPECT_EQ(r.events_detected, 1);  // the second stop is never flagged
  EXPECT_DOUBLE_EQ(r.event_recall, 0.5);
  ASSERT_EQ(r.event_latency_s.size(), 2u);
  EXPECT_NEAR(r.event_latency_s[0], 0.5, 1e-9);
  EXPECT_LT(r.event_latency_s[1], 0);
  EXPECT_LT(r.latency_s, 0);  // one event never detected: no worst latency
  EXPECT_EQ(r.false_events, 1);
  EXPECT_NEAR(r.false_events_per_min, 1.0 / (24.0 / 60.0), 0.2);  // 24 s outside the truth
  const nlohmann::json j = r.toJson();
  EXPECT_TRUE(j["event_latency_s"][1].is_null());
}

TEST(DetectionEvents, ShortStillsAreNoTruth) {
  const auto frames = frames10Hz(10);
  // A 0.2 s still at a command change and a 3 s stop; the estimator flags only the stop.
  const std::vector<std::pair<double, double>> truth = {{1.0, 1.2}, {4, 7}};
  const std::vector<Event> ev = {at(3.95, "stationary_start"), at(6.95, "stationary_end")};
  const DetectionResult r = gradeDetection(stationarySpec(), frames, ev, truth, {0.0, 0.0});
  EXPECT_EQ(r.events_too_short, 1);
  EXPECT_EQ(r.events, 1);
  EXPECT_DOUBLE_EQ(r.recall, 1.0);  // the short still is not a truth frame either
  DetectionSpec keep = stationarySpec();
  keep.min_duration_s = 0;
  EXPECT_LT(gradeDetection(keep, frames, ev, truth, {0.0, 0.0}).recall, 1.0);
}

TEST(DetectionEvents, FramesBeforeTheGradingStartAndTheInitAreCountedApart) {
  const auto frames = frames10Hz(10);
  const std::vector<std::pair<double, double>> truth = {{0, 6}};  // a 6 s stop at the start
  // The estimator initializes at 1.0 s and flags from then on.
  const std::vector<Event> ev = {at(0.95, "stationary_start"), at(5.95, "stationary_end")};
  const DetectionResult r = gradeDetection(stationarySpec(), frames, ev, truth, {1.5, 1.0});
  EXPECT_EQ(r.frames_not_graded, 15);
  EXPECT_EQ(r.truth_frames_not_graded, 15);
  EXPECT_EQ(r.frames_before_init, 0);
  EXPECT_DOUBLE_EQ(r.recall, 1.0);  // 1.5..6 s all flagged; 0..1.5 s not graded
  EXPECT_NEAR(r.event_latency_s.at(0), 0.0, 1e-9);
  // Graded from 0.5 s: 0.5..1.0 s precede the init and are misses, said as such.
  const DetectionResult early = gradeDetection(stationarySpec(), frames, ev, truth, {0.5, 1.0});
  EXPECT_EQ(early.frames_before_init, 5);
  EXPECT_EQ(early.truth_frames_before_init, 5);
  EXPECT_NEAR(early.recall, 50.0 / 55.0, 1e-9);
}

TEST(DetectionEvents, NoTruthIsNotMeasured) {
  const auto frames = frames10Hz(5);
  const DetectionResult r = gradeDetection(stationarySpec(), frames, {}, {}, {0.0, 0.0});
  EXPECT_LT(r.recall, 0);
  EXPECT_LT(r.event_recall, 0);
  Checks c;
  DetectionSpec spec = stationarySpec();
  spec.recall_min = 0.9;
  spec.event_recall_min = 0.9;
  c.detections.push_back(spec);
  RunMetrics m;
  m.detections[spec.key()] = r;
  int seen = 0;
  for (const auto& chk : test::ownChecks(c, m)) {
    if (chk.name.rfind("detect.", 0) != 0) continue;
    ++seen;
    EXPECT_FALSE(chk.passed) << chk.name;
    EXPECT_NE(chk.detail.find("not measured"), std::string::npos) << chk.detail;
  }
  EXPECT_EQ(seen, 2);
}

}  // namespace
}  // namespace gf
