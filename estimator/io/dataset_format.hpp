// The on-disk dataset layout shared by the sim's DatasetWriter and the estimator's
// DatasetReader (see docs/dataset-format.md): file names, CSV headers, the format version,
// number formatting that reads back bit-identical, and the one measurement order.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "estimator/types/measurements.hpp"

namespace gf::dataset {

constexpr int kVersion = 2;                                  // dataset.json "version" (2: GNSS)
constexpr int kMinVersion = 1;                               // oldest version the reader accepts
constexpr const char* kFormatName = "groundfusion-dataset";  // dataset.json "format"

constexpr const char* kManifestFile = "dataset.json";   // written last: marks the dataset complete
constexpr const char* kCalibrationFile = "calibration.yaml";
constexpr const char* kImuFile = "imu.csv";
constexpr const char* kWheelFile = "wheel.csv";
constexpr const char* kRgbdFile = "rgbd.csv";             // index of the RGB-D frames
constexpr const char* kTruthFile = "groundtruth.tum";
constexpr const char* kFaultsFile = "faults.jsonl";
constexpr const char* kRgbDir = "rgb";
constexpr const char* kDepthDir = "depth";
constexpr const char* kSegmentDir = "segment";
constexpr const char* kGnssDir = "gnss";
constexpr const char* kGnssEpochsFile = "gnss/epochs.csv";  // bit-exact GnssEpoch stream
constexpr const char* kGnssObsFile = "gnss/obs.rnx";        // RINEX 3 observations (other tools)
constexpr const char* kGnssNavFile = "gnss/nav.rnx";        // RINEX 3 navigation (ephemeris used)
constexpr const char* kGnssTruthFile = "gnss/truth.csv";    // antenna + receiver clock truth
constexpr const char* kGnssSatellitesFile = "gnss/satellites.csv";  // per epoch and satellite

constexpr const char* kImuHeader = "t_ns,wx,wy,wz,ax,ay,az";
constexpr const char* kWheelHeader = "t_ns,v_mps,omega_radps,ticks_left,ticks_right";
constexpr const char* kRgbdHeader = "t_ns,rgb,depth,segment";

/// Rank of a measurement type when two measurements share a timestamp:
/// IMU (0) < wheel (1) < RGB-D (2) < GNSS (3) -- the order of the gf::Measurement variant.
inline int typeRank(const Measurement& m) { return static_cast<int>(m.index()); }

/// The one stream order used live and on replay: by t_ns, ties broken by typeRank.
/// Same-type measurements never share a timestamp (per-stream times are strictly increasing).
inline bool measurementBefore(const Measurement& a, const Measurement& b) {
  const TimeNs ta = timeOf(a), tb = timeOf(b);
  return ta != tb ? ta < tb : typeRank(a) < typeRank(b);
}

/// Shortest decimal text that reads back to the identical double (std::to_chars).
/// Throws std::invalid_argument for NaN or infinity.
std::string formatDouble(double v);

/// "<t_ns>.png"
std::string imageName(TimeNs t_ns);
/// Parses "<int64>.png" (optional leading '-', digits only); false for anything else.
bool parseImageName(const std::string& name, TimeNs& t_ns);

/// Strict reader of one CSV file with a fixed header; errors name "file:line".
class CsvReader {
 public:
  /// Opens `path` (shown in messages as `label`) and checks the header line exactly.
  /// Throws gf::InputError.
  CsvReader(const std::string& path, const std::string& label, const std::string& header);

  /// Reads the next row; false at end of file. Throws on a blank line or a wrong field count.
  bool next();
  std::int64_t int64At(std::size_t col) const;  // integer field
  double doubleAt(std::size_t col) const;       // finite number field
  const std::string& stringAt(std::size_t col) const { return fields_.at(col); }
  int line() const { return line_; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::ifstream in_;
  std::string label_;
  std::vector<std::string> columns_;
  std::vector<std::string> fields_;
  int line_ = 1;
};

}  // namespace gf::dataset
