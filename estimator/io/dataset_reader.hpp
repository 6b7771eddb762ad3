// Replays a recorded dataset folder (layout: docs/dataset-format.md) as the same time-ordered
// stream of gf::Measurement the live simulator produces: sorted by t_ns, ties broken by
// IMU < wheel < RGB-D < GNSS (gf::dataset::measurementBefore).
//
// Strict: the manifest (dataset.json, written last by the writer) must exist, CSV headers and
// rows must be exact, every image named in rgbd.csv must exist and be named "<t_ns>.png" for its
// row's t_ns, images must have the documented type. Every error is a gf::InputError naming the
// file (and line) and what was expected.
//
// Streaming: the small CSV rows are read up front (so malformed rows fail at construction);
// images are decoded one frame at a time in next().
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "estimator/types/calibration.hpp"
#include "estimator/types/measurements.hpp"

namespace gf {

/// One injected fault as recorded in faults.jsonl (seconds on the scenario clock).
struct DatasetFault {
  std::string type;
  double start_s = 0, end_s = 0;
};

/// One faults.jsonl line ({"type", "start", "end"}, s); throws InputError starting with `where`
/// ("file:line: ") when it is not one.
DatasetFault parseFaultLine(const std::string& text, const std::string& where);

class DatasetReader {
 public:
  /// Opens and validates `dir`. Throws gf::InputError.
  explicit DatasetReader(const std::string& dir);

  const Calibration& calibration() const { return calib_; }

  /// Next measurement in stream order; false once all are delivered. Decodes the images of an
  /// RGB-D frame here (throws gf::InputError for an undecodable image or a wrong type/size).
  bool next(Measurement& m);

  /// Total number of measurements in the stream (IMU + wheel + RGB-D + GNSS).
  std::size_t count() const { return imu_.size() + wheel_.size() + frames_.size() + gnss_.size(); }

  /// The parsed dataset.json.
  const nlohmann::json& manifest() const { return manifest_; }
  /// Faults recorded in faults.jsonl (empty when the file is absent).
  const std::vector<DatasetFault>& faults() const { return faults_; }
  /// Whether the dataset has faults.jsonl (an absent file: the fault timeline is unknown).
  bool hasFaultTimeline() const { return has_faults_; }
  /// Path of groundtruth.tum (body frame T_w_b; read it with gf::readTum), "" when absent.
  std::string groundTruthPath() const;
  /// Path of the segmentation image of the frame at t_ns, "" when none was recorded.
  std::string segmentPath(TimeNs t_ns) const;
  const std::string& dir() const { return dir_; }

 private:
  struct FrameRef {
    TimeNs t_ns = 0;
    std::string rgb, depth, segment;  // paths relative to dir_ ("" segment = none)
  };

  void readManifest();
  void readImu();
  void readWheel();
  void readFrames();
  void readFaults();
  void readGnss();
  void checkCounts() const;
  RgbdFrame loadFrame(const FrameRef& f) const;

  std::string dir_;
  nlohmann::json manifest_;
  Calibration calib_;
  std::vector<ImuSample> imu_;
  std::vector<WheelSample> wheel_;
  std::vector<FrameRef> frames_;
  std::vector<GnssEpoch> gnss_;  // gnss/epochs.csv (format version 2)
  std::vector<DatasetFault> faults_;
  bool has_faults_ = false;
  std::size_t i_imu_ = 0, i_wheel_ = 0, i_frame_ = 0, i_gnss_ = 0;  // next unread of each stream
};

}  // namespace gf
