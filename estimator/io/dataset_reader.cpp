#include "estimator/io/dataset_reader.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "estimator/gnss/gnss_epoch_csv.hpp"
#include "estimator/io/dataset_format.hpp"
#include "estimator/io/strict_yaml.hpp"

namespace gf {
namespace fs = std::filesystem;
namespace {

constexpr TimeNs kNoTime = INT64_MAX;  // an exhausted stream

/// Per-stream timestamps must strictly increase (the merge and the image names rely on it).
void checkIncreasing(const dataset::CsvReader& csv, TimeNs t, TimeNs prev, bool first) {
  if (!first && t <= prev)
    csv.fail("field 't_ns': expected a time after the previous row's " + std::to_string(prev) +
             ", got " + std::to_string(t));
}

/// Validates "<sub>/<t_ns>.png" for the row's t_ns and that the file exists; returns it.
std::string checkImage(const dataset::CsvReader& csv, std::size_t col, const std::string& sub,
                       TimeNs t, const std::string& dir) {
  const std::string& rel = csv.stringAt(col);
  const std::string want = sub + "/" + dataset::imageName(t);
  TimeNs named = 0;
  const bool prefix_ok = rel.compare(0, sub.size() + 1, sub + "/") == 0;
  if (!prefix_ok || !dataset::parseImageName(rel.substr(sub.size() + 1), named) || named != t)
    csv.fail("expected image name '" + want + "' (<t_ns>.png for this row's t_ns), got '" + rel +
             "'");
  if (!fs::is_regular_file(fs::path(dir) / rel))
    csv.fail("image '" + rel + "' named in the index does not exist in " + dir);
  return rel;
}

std::size_t countOf(const nlohmann::json& counts, const char* key, const std::string& file) {
  if (!counts.contains(key) || !counts[key].is_number_unsigned())
    throw InputError(file + ": counts." + key + ": expected a non-negative integer");
  return counts[key].get<std::size_t>();
}

TimeNs headTime(const std::vector<ImuSample>& v, std::size_t i) { return i < v.size() ? v[i].t_ns : kNoTime; }
TimeNs headTime(const std::vector<WheelSample>& v, std::size_t i) { return i < v.size() ? v[i].t_ns : kNoTime; }

}  // namespace

DatasetReader::DatasetReader(const std::string& dir) : dir_(dir) {
  if (!fs::is_directory(dir_)) throw InputError(dir_ + ": dataset folder does not exist");
  readManifest();
  calib_ = loadCalibration((fs::path(dir_) / dataset::kCalibrationFile).string());
  readImu();
  readWheel();
  readFrames();
  readFaults();
  readGnss();
  checkCounts();
}

void DatasetReader::readManifest() {
  const std::string path = (fs::path(dir_) / dataset::kManifestFile).string();
  std::ifstream in(path);
  if (!in)
    throw InputError(path + ": missing: the dataset is incomplete (the writer writes " +
                     dataset::kManifestFile + " last; was the recording interrupted?)");
  try {
    manifest_ = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  if (!manifest_.is_object() || manifest_.value("format", "") != dataset::kFormatName)
    throw InputError(path + ": expected \"format\": \"" + dataset::kFormatName + "\"");
  if (!manifest_.contains("version") || !manifest_["version"].is_number_integer() ||
      manifest_["version"].get<int>() < dataset::kMinVersion ||
      manifest_["version"].get<int>() > dataset::kVersion)
    throw InputError(path + ": expected \"version\": " + std::to_string(dataset::kMinVersion) +
                     ".." + std::to_string(dataset::kVersion) + " (this reader's format versions), got " + manifest_.value("version", nlohmann::json()).dump());
  if (!manifest_.contains("counts") || !manifest_["counts"].is_object())
    throw InputError(path + ": expected a \"counts\" object");
}

void DatasetReader::readImu() {
  const fs::path path = fs::path(dir_) / dataset::kImuFile;
  if (!fs::exists(path)) return;  // checkCounts() rejects a missing file the manifest counts
  dataset::CsvReader csv(path.string(), dataset::kImuFile, dataset::kImuHeader);
  while (csv.next()) {
    ImuSample s;
    s.t_ns = csv.int64At(0);
    checkIncreasing(csv, s.t_ns, imu_.empty() ? 0 : imu_.back().t_ns, imu_.empty());
    s.gyro = {csv.doubleAt(1), csv.doubleAt(2), csv.doubleAt(3)};
    s.acc = {csv.doubleAt(4), csv.doubleAt(5), csv.doubleAt(6)};
    imu_.push_back(s);
  }
}

void DatasetReader::readWheel() {
  const fs::path path = fs::path(dir_) / dataset::kWheelFile;
  if (!fs::exists(path)) return;
  dataset::CsvReader csv(path.string(), dataset::kWheelFile, dataset::kWheelHeader);
  while (csv.next()) {
    WheelSample s;
    s.t_ns = csv.int64At(0);
    checkIncreasing(csv, s.t_ns, wheel_.empty() ? 0 : wheel_.back().t_ns, wheel_.empty());
    s.v_mps = csv.doubleAt(1);
    s.omega_radps = csv.doubleAt(2);
    s.ticks_left = csv.int64At(3);
    s.ticks_right = csv.int64At(4);
    wheel_.push_back(s);
  }
}

void DatasetReader::readFrames() {
  const fs::path path = fs::path(dir_) / dataset::kRgbdFile;
  if (!fs::exists(path)) return;
  dataset::CsvReader csv(path.string(), dataset::kRgbdFile, dataset::kRgbdHeader);
  while (csv.next()) {
    FrameRef f;
    f.t_ns = csv.int64At(0);
    checkIncreasing(csv, f.t_ns, frames_.empty() ? 0 : frames_.back().t_ns, frames_.empty());
    f.rgb = checkImage(csv, 1, dataset::kRgbDir, f.t_ns, dir_);
    f.depth = checkImage(csv, 2, dataset::kDepthDir, f.t_ns, dir_);
    if (!csv.stringAt(3).empty()) f.segment = checkImage(csv, 3, dataset::kSegmentDir, f.t_ns, dir_);
    frames_.push_back(std::move(f));
  }
}

DatasetFault parseFaultLine(const std::string& text, const std::string& where) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    throw InputError(where + "expected one JSON object {\"type\":..,\"start\":s,\"end\":s}");
  }
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string() || !j.contains("start") ||
      !j["start"].is_number() || !j.contains("end") || !j["end"].is_number())
    throw InputError(where + "expected {\"type\": string, \"start\": seconds, \"end\": seconds}");
  return {j["type"].get<std::string>(), j["start"].get<double>(), j["end"].get<double>()};
}

void DatasetReader::readFaults() {
  const fs::path path = fs::path(dir_) / dataset::kFaultsFile;
  std::ifstream in(path);
  if (!in) return;
  has_faults_ = true;
  int line = 0;
  for (std::string s; std::getline(in, s);) {
    ++line;
    faults_.push_back(parseFaultLine(s, std::string(dataset::kFaultsFile) + ":" + std::to_string(line) + ": "));
  }
}

void DatasetReader::readGnss() {
  const fs::path path = fs::path(dir_) / dataset::kGnssEpochsFile;
  if (fs::exists(path)) gnss_ = gnss::readGnssEpochsCsv(path.string(), dataset::kGnssEpochsFile);
}

void DatasetReader::checkCounts() const {
  const std::string file = dataset::kManifestFile;
  const nlohmann::json& c = manifest_["counts"];
  const auto check = [&](const char* key, std::size_t got, const char* data_file) {
    const std::size_t want = countOf(c, key, file);
    if (want != got)
      throw InputError(std::string(data_file) + ": holds " + std::to_string(got) + " rows but " +
                       file + " counts " + std::to_string(want) + " (" + key + ")" +
                       (got == 0 ? " -- is the file missing?" : ""));
  };
  check("imu", imu_.size(), dataset::kImuFile);
  check("wheel", wheel_.size(), dataset::kWheelFile);
  check("rgbd", frames_.size(), dataset::kRgbdFile);
  if (c.contains("gnss")) check("gnss", gnss_.size(), dataset::kGnssEpochsFile);
}

std::string DatasetReader::groundTruthPath() const {
  const fs::path p = fs::path(dir_) / dataset::kTruthFile;
  return fs::exists(p) ? p.string() : std::string();
}

std::string DatasetReader::segmentPath(TimeNs t_ns) const {
  for (const auto& f : frames_)
    if (f.t_ns == t_ns && !f.segment.empty()) return (fs::path(dir_) / f.segment).string();
  return {};
}

RgbdFrame DatasetReader::loadFrame(const FrameRef& f) const {
  const auto load = [&](const std::string& rel, int type, const char* type_name) {
    const std::string path = (fs::path(dir_) / rel).string();
    cv::Mat img = cv::imread(path, cv::IMREAD_UNCHANGED);
    if (img.empty()) throw InputError(path + ": cannot decode the PNG image");
    if (img.type() != type)
      throw InputError(path + ": expected a " + type_name + " PNG, got OpenCV type " +
                       std::to_string(img.type()) + " with " + std::to_string(img.channels()) +
                       " channel(s)");
    if (img.cols != calib_.cam.width || img.rows != calib_.cam.height)
      throw InputError(path + ": expected " + std::to_string(calib_.cam.width) + "x" +
                       std::to_string(calib_.cam.height) + " px (calibration.yaml), got " +
                       std::to_string(img.cols) + "x" + std::to_string(img.rows));
    return img;
  };
  RgbdFrame fr;
  fr.t_ns = f.t_ns;
  fr.rgb = load(f.rgb, CV_8UC3, "8-bit 3-channel colour");
  fr.depth = load(f.depth, CV_16UC1, "16-bit 1-channel depth (mm)");
  return fr;
}

bool DatasetReader::next(Measurement& m) {
  const TimeNs ti = headTime(imu_, i_imu_), tw = headTime(wheel_, i_wheel_);
  const TimeNs tf = i_frame_ < frames_.size() ? frames_[i_frame_].t_ns : kNoTime;
  const TimeNs tg = i_gnss_ < gnss_.size() ? gnss_[i_gnss_].t_ns : kNoTime;
  if (ti == kNoTime && tw == kNoTime && tf == kNoTime && tg == kNoTime) return false;
  // Smallest time wins; on a tie the lower type rank (IMU < wheel < RGB-D < GNSS) wins.
  if (ti <= tw && ti <= tf && ti <= tg) {
    m = imu_[i_imu_++];
  } else if (tw <= tf && tw <= tg) {
    m = wheel_[i_wheel_++];
  } else if (tf <= tg) {
    m = loadFrame(frames_[i_frame_++]);
  } else {
    m = gnss_[i_gnss_++];
  }
  return true;
}

}  // namespace gf
