// Detection checks: the estimator's events graded per camera frame against the truth (the
// fault timeline, or ground-truth stillness). Point events (e.g. wheel_anomaly) flag the frame
// they name; interval events (<event>_start / <event>_end, e.g. stationary) flag every frame
// between them. The label truths (wheel_invalid, camera_degraded: labels.csv, per camera frame)
// come from labelWindows (scenarios/run/sim_truth.hpp); run_outputs picks the source.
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
  int truth_frames = 0, flagged_frames = 0, hits = 0, false_alarms = 0, other_frames = 0;
  double recall = 0, precision = 0, false_alarm_rate = 0;
  double latency_s = -1;         // worst first-detection latency over truth windows; -1 = never
  nlohmann::json toJson() const;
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

DetectionResult gradeDetection(const DetectionSpec& spec, const std::vector<double>& frame_times,
                               const std::vector<Event>& events,
                               const std::vector<std::pair<double, double>>& truth);

}  // namespace gf
