// Detection checks: the estimator's events graded per camera frame against the truth (the
// fault timeline, or ground-truth stillness), and per event (each truth window one event).
// Point events (e.g. wheel_anomaly) flag the frame they name; interval events (<event>_start /
// <event>_end, e.g. stationary) flag every frame between them. The label truths (wheel_invalid,
// camera_degraded: labels.csv, per camera frame) come from labelWindows
// (scenarios/run/sim_truth.hpp); run_outputs picks the source. The frames are every camera frame
// of the run, not the ones the estimator chose to process; those before the grading start are
// counted apart, those after it but before the estimator initialized are graded (a truth frame
// there is a miss) and counted too.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "estimator/io/tum.hpp"
#include "estimator/types/event.hpp"
#include "scenarios/core/scenario.hpp"
#include "sim/simulator.hpp"

namespace gf {

struct DetectionResult {
  // Per frame, over the graded frames (from the grading start on). A ratio whose denominator
  // is 0 is not measured (null in JSON, < 0 here).
  int truth_frames = 0, flagged_frames = 0, hits = 0, false_alarms = 0, other_frames = 0;
  double recall = -1, precision = -1, false_alarm_rate = -1;
  double latency_s = -1;         // worst first-detection latency over truth windows; -1 = never
  int frames_not_graded = 0, truth_frames_not_graded = 0;  // before the grading start
  int frames_before_init = 0, truth_frames_before_init = 0;  // graded, estimator not yet running
  // Per event: truth windows of at least the minimum duration, clipped to the grading span.
  int events = 0, events_detected = 0, events_too_short = 0;
  double event_recall = -1;
  std::vector<double> event_latency_s;  // per event, first flagged frame - window start; -1 never
  int false_events = 0;                 // runs of flagged frames touching no truth window
  double false_events_per_min = -1;     // per minute of graded time outside the truth
  std::string missing;  // the run lacks the truth (labels, fault timeline): not graded, not measured
  nlohmann::json toJson() const;
};

/// The graded span of a run: camera frames from from_s on; init_s the estimator's
/// initialization time (< 0: never).
struct GradingSpan {
  double from_s = 0;
  double init_s = 0;
};

/// Ground-truth stillness, sample by sample (long runs keep no truth): windows [start, end) s
/// where speed < 1 cm/s and yaw/roll/pitch rate < 0.5 deg/s between consecutive samples.
class StillWindows {
 public:
  void add(const StampedPose& p);
  /// The windows so far; an open one ends just after the last sample.
  std::vector<std::pair<double, double>> windows() const;

 private:
  bool has_prev_ = false;
  StampedPose prev_;
  double open_ = -1;  // s, start of the open window; < 0: none
  std::vector<std::pair<double, double>> closed_;
};

/// Truth windows [start, end) s: the fault windows of that type, or for "stationary" the
/// stretches where ground-truth speed < 1 cm/s and yaw/roll/pitch rate < 0.5 deg/s.
std::vector<std::pair<double, double>> truthWindows(const std::string& truth,
                                                    const std::vector<sim::FaultEvent>& faults,
                                                    const std::vector<StampedPose>& gt);
/// The same with the stillness windows already computed (StillWindows over the full truth).
std::vector<std::pair<double, double>> truthWindows(
    const std::string& truth, const std::vector<sim::FaultEvent>& faults,
    const std::vector<std::pair<double, double>>& still);

/// frame_times: every camera frame of the run (sorted); truth: its windows (sorted, disjoint).
DetectionResult gradeDetection(const DetectionSpec& spec, const std::vector<double>& frame_times,
                               const std::vector<Event>& events,
                               const std::vector<std::pair<double, double>>& truth,
                               const GradingSpan& span = {});

}  // namespace gf
