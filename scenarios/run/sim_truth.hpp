// Truth files of a simulated run or recording (layout: docs/dataset-format.md), and the
// per-frame labels read back for detection grading.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "estimator/types/measurements.hpp"
#include "sim/dataset/truth_labels.hpp"

namespace gf {

/// Notes the wheel-sample and camera-frame times of m (the rows of labels.csv).
void noteLabelTime(const Measurement& m, sim::LabelTimes& times);

/// Writes groundtruth_cam.tum, groundtruth_imu.tum, labels.csv, faults.jsonl (with params and
/// truth) and, when wheel_truth, wheel_truth.csv into dir. Throws std::runtime_error on I/O.
void writeSimTruth(const std::string& dir, const sim::Simulator& sim,
                   const sim::LabelTimes& times, bool wheel_truth);

/// One camera-frame row of labels.csv.
struct FrameLabel {
  double t = 0;  // s
  bool stationary = false, wheel_invalid = false, camera_degraded = false;
};

/// The "rgbd" rows of labels.csv. Throws InputError with file:line on a malformed row.
std::vector<FrameLabel> readFrameLabels(const std::string& path);

/// Truth windows [start, end) s where `label` ("stationary", "wheel_invalid" or
/// "camera_degraded") holds: from a flagged frame to the next unflagged one (the last flagged
/// frame's window ends just after it). Throws std::invalid_argument on an unknown label.
std::vector<std::pair<double, double>> labelWindows(const std::vector<FrameLabel>& labels,
                                                    const std::string& label);

/// True for the truths graded from labels.csv rather than the fault timeline.
bool isLabelTruth(const std::string& truth);

}  // namespace gf
