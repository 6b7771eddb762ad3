// Records a simulation run to a dataset folder (layout: docs/dataset-format.md) that
// gf::DatasetReader replays bit-identically.
//
// Atomic as a whole: data files are written into the folder as the run goes; dataset.json (the
// manifest) is written last, in finish(). A folder without a manifest is an incomplete
// recording and the reader rejects it.
#pragma once

#include <cstddef>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "estimator/io/atomic_stream.hpp"
#include "estimator/types/calibration.hpp"
#include "estimator/types/measurements.hpp"
#include "sim/gnss/gnss_truth.hpp"
#include "sim/simulator.hpp"

namespace gf::sim {

struct DatasetWriterOptions {
  // PNG zlib level 0 (fastest, stored) .. 9 (smallest); lossless at any level. 0 by default:
  // measured on office3 640x480 frames (docs/performance.md), level 1 took 19.8 + 9.5 ms to encode
  // (RGB + depth) and 7.8 + 2.8 ms to decode per frame, level 0 10.1 + 5.3 and 3.7 + 1.0 ms, for
  // 1.5 MB per frame instead of 0.8 MB (a raw ROS bag's size).
  int png_compression = 0;
};

class DatasetWriter {
 public:
  /// Creates `dir` (must not exist or be empty: datasets are never mixed) and writes
  /// calibration.yaml. Throws std::runtime_error.
  DatasetWriter(const std::string& dir, const Calibration& calib, DatasetWriterOptions opt = {});
  ~DatasetWriter();
  DatasetWriter(const DatasetWriter&) = delete;
  DatasetWriter& operator=(const DatasetWriter&) = delete;

  /// Appends one measurement. Per stream, t_ns must strictly increase. An RgbdFrame must hold
  /// rgb CV_8UC3 and depth CV_16UC1 of the calibration's size. A GnssEpoch goes to
  /// gnss/epochs.csv (bit-exact) and, at finish(), gnss/obs.rnx. Throws std::invalid_argument
  /// on bad input, std::runtime_error on I/O failure.
  void write(const Measurement& m);
  /// An RGB-D frame with its segmentation image (CV_8UC1 or CV_16UC1 labels, same size).
  void write(const RgbdFrame& frame, const cv::Mat& segment);

  /// Ground truth of the robot body, T_w_b, to groundtruth.tum (TUM, seconds). Call once.
  void writeTruth(const std::vector<TruthSample>& truth);
  /// The injected faults to faults.jsonl ({"type":..,"start":s,"end":s} per line). Call once.
  void writeFaults(const std::vector<FaultEvent>& faults);
  /// The simulated receiver's truth: gnss/truth.csv, gnss/satellites.csv, gnss/nav.rnx (and the
  /// approximate position of obs.rnx). Call once, before finish().
  void writeGnssTruth(const GnssTruthLog& log);

  /// Publishes the CSVs (written under "<name>.tmp" until now) and writes dataset.json last:
  /// a dataset without dataset.json is incomplete; every file is complete or absent (images
  /// too: written to a temporary name and renamed). No write after this.
  void finish();

  std::size_t count() const { return n_imu_ + n_wheel_ + n_rgbd_ + n_gnss_; }

 private:
  void writeImu(const ImuSample& s);
  void writeWheel(const WheelSample& s);
  void writeFrame(const RgbdFrame& f, const cv::Mat* segment);
  void writeGnss(const GnssEpoch& e);
  void writePng(const std::string& rel, const cv::Mat& img) const;
  void noteTime(TimeNs t);
  void checkOpen() const;

  std::string dir_;
  Calibration calib_;
  DatasetWriterOptions opt_;
  // CSVs under temporary names until finish() (AtomicOfstream); gnss_ opened at the first epoch.
  std::unique_ptr<AtomicOfstream> imu_, wheel_, rgbd_, gnss_;
  std::vector<GnssEpoch> gnss_epochs_;         // for obs.rnx at finish()
  Eigen::Vector3d gnss_approx_ecef_ = Eigen::Vector3d::Zero();
  double gnss_rate_hz_ = 1;
  std::size_t n_imu_ = 0, n_wheel_ = 0, n_rgbd_ = 0, n_segment_ = 0, n_gnss_ = 0;
  std::size_t n_truth_ = 0, n_faults_ = 0;
  TimeNs last_imu_ = 0, last_wheel_ = 0, last_rgbd_ = 0, last_gnss_ = 0;  // per-stream order checks
  TimeNs t_first_ = 0, t_last_ = 0;                       // span of the stored measurements
  bool finished_ = false;
};

}  // namespace gf::sim
