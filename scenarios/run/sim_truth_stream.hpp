// The live simulator's ground truth streamed through a run (long runs: memory flat). Each
// step's body-truth samples go to the run's TUM truth files (TruthStream, groundtruth_cam.tum,
// groundtruth_imu.tum) and to labels.csv (sim::LabelStream), and the simulator forgets them.
// Used when nothing else needs the whole history (no --record, no --map).
#pragma once

#include <string>
#include <vector>

#include "estimator/types/measurements.hpp"
#include "scenarios/run/truth_stream.hpp"
#include "sim/dataset/label_stream.hpp"
#include "sim/simulator.hpp"

namespace gf {

class SimTruthSink {
 public:
  /// Opens groundtruth_cam.tum / groundtruth_imu.tum (temporary names) in `dir`.
  SimTruthSink(const std::string& dir, const Calibration& calib);
  /// A labels.csv row for a wheel sample or camera frame (call in stream order).
  void note(const Measurement& m);
  /// Moves the simulator's new truth samples into the files, the labels and `truth`.
  void pull(sim::Simulator& sim, TruthStream& truth);
  /// Last pull, then publishes groundtruth_cam/imu.tum, labels.csv and faults.jsonl.
  void finish(sim::Simulator& sim, TruthStream& truth);

 private:
  std::string dir_;
  sim::FrameTruthWriter frames_;
  sim::LabelStream labels_;
  std::vector<sim::TruthSample> body_;       // reused buffers
  std::vector<sim::WheelTruthSample> wheel_;
  std::vector<StampedPose> poses_;
};

}  // namespace gf
