#include "sim/dataset/dataset_writer.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "estimator/gnss/gnss_epoch_csv.hpp"
#include "estimator/io/atomic_file.hpp"
#include "estimator/io/dataset_format.hpp"
#include "estimator/io/tum.hpp"
#include "estimator/io/tum_writer.hpp"
#include "sim/gnss/gnss_export.hpp"

namespace gf::sim {
namespace fs = std::filesystem;
namespace {

using dataset::formatDouble;

std::unique_ptr<AtomicOfstream> openCsv(const fs::path& path, const char* header) {
  auto out = std::make_unique<AtomicOfstream>(path.string());  // throws when it cannot open
  out->stream() << header << '\n';
  return out;
}

void checkIncreasing(const char* stream, std::size_t n, TimeNs prev, TimeNs t) {
  if (n > 0 && t <= prev)
    throw std::invalid_argument(std::string("DatasetWriter: ") + stream + " t_ns " +
                                std::to_string(t) + " is not after the previous " +
                                std::to_string(prev));
}

}  // namespace

DatasetWriter::DatasetWriter(const std::string& dir, const Calibration& calib,
                             DatasetWriterOptions opt)
    : dir_(dir), calib_(calib), opt_(opt) {
  if (opt_.png_compression < 0 || opt_.png_compression > 9)
    throw std::invalid_argument("DatasetWriter: png_compression must be in [0, 9]");
  std::error_code ec;
  if (fs::exists(dir_) && !fs::is_empty(dir_, ec))
    throw std::runtime_error(dir_ + ": dataset folder exists and is not empty (refusing to mix "
                             "recordings; remove it or choose another folder)");
  fs::create_directories(fs::path(dir_) / dataset::kRgbDir, ec);
  fs::create_directories(fs::path(dir_) / dataset::kDepthDir, ec);
  if (ec || !fs::is_directory(fs::path(dir_) / dataset::kDepthDir))
    throw std::runtime_error(dir_ + ": cannot create the dataset folders");
  saveCalibration((fs::path(dir_) / dataset::kCalibrationFile).string(), calib_);
  imu_ = openCsv(fs::path(dir_) / dataset::kImuFile, dataset::kImuHeader);
  wheel_ = openCsv(fs::path(dir_) / dataset::kWheelFile, dataset::kWheelHeader);
  rgbd_ = openCsv(fs::path(dir_) / dataset::kRgbdFile, dataset::kRgbdHeader);
}

DatasetWriter::~DatasetWriter() = default;  // without finish(): no manifest = incomplete

void DatasetWriter::checkOpen() const {
  if (finished_) throw std::logic_error("DatasetWriter: write after finish()");
}

void DatasetWriter::noteTime(TimeNs t) {
  if (count() == 0) t_first_ = t_last_ = t;
  t_first_ = std::min(t_first_, t);
  t_last_ = std::max(t_last_, t);
}

void DatasetWriter::write(const Measurement& m) {
  checkOpen();
  if (const auto* s = std::get_if<ImuSample>(&m)) return writeImu(*s);
  if (const auto* s = std::get_if<WheelSample>(&m)) return writeWheel(*s);
  if (const auto* f = std::get_if<RgbdFrame>(&m)) return writeFrame(*f, nullptr);
  writeGnss(std::get<GnssEpoch>(m));
}

void DatasetWriter::writeGnss(const GnssEpoch& e) {
  checkIncreasing("GNSS", n_gnss_, last_gnss_, e.t_ns);
  if (n_gnss_ == 0) {
    std::error_code ec;
    fs::create_directories(fs::path(dir_) / dataset::kGnssDir, ec);
    gnss_ = openCsv(fs::path(dir_) / dataset::kGnssEpochsFile, gnss::kGnssEpochsHeader);
  }
  gnss::writeGnssEpochRows(gnss_->stream(), e);
  gnss_epochs_.push_back(e);
  noteTime(e.t_ns);
  last_gnss_ = e.t_ns;
  ++n_gnss_;
}

void DatasetWriter::writeGnssTruth(const GnssTruthLog& log) {
  checkOpen();
  std::error_code ec;
  fs::create_directories(fs::path(dir_) / dataset::kGnssDir, ec);
  writeGnssTruthCsv((fs::path(dir_) / dataset::kGnssTruthFile).string(), log);
  writeGnssSatellitesCsv((fs::path(dir_) / dataset::kGnssSatellitesFile).string(), log);
  writeGnssNav((fs::path(dir_) / dataset::kGnssNavFile).string(), log);
  gnss_approx_ecef_ = log.approx_pos_ecef_m;
  gnss_rate_hz_ = log.rate_hz;
}

void DatasetWriter::write(const RgbdFrame& frame, const cv::Mat& segment) {
  checkOpen();
  writeFrame(frame, &segment);
}

void DatasetWriter::writeImu(const ImuSample& s) {
  checkIncreasing("IMU", n_imu_, last_imu_, s.t_ns);
  const std::string line = std::to_string(s.t_ns) + ',' + formatDouble(s.gyro.x()) + ',' +
                           formatDouble(s.gyro.y()) + ',' + formatDouble(s.gyro.z()) + ',' +
                           formatDouble(s.acc.x()) + ',' + formatDouble(s.acc.y()) + ',' +
                           formatDouble(s.acc.z()) + '\n';
  imu_->stream() << line;
  noteTime(s.t_ns);
  last_imu_ = s.t_ns;
  ++n_imu_;
}

void DatasetWriter::writeWheel(const WheelSample& s) {
  checkIncreasing("wheel", n_wheel_, last_wheel_, s.t_ns);
  const std::string line = std::to_string(s.t_ns) + ',' + formatDouble(s.v_mps) + ',' +
                           formatDouble(s.omega_radps) + ',' + std::to_string(s.ticks_left) +
                           ',' + std::to_string(s.ticks_right) + '\n';
  wheel_->stream() << line;
  noteTime(s.t_ns);
  last_wheel_ = s.t_ns;
  ++n_wheel_;
}

void DatasetWriter::writePng(const std::string& rel, const cv::Mat& img) const {
  const std::vector<int> params{cv::IMWRITE_PNG_COMPRESSION, opt_.png_compression};
  const std::string path = (fs::path(dir_) / rel).string();
  std::vector<uchar> png;  // encoded, then written to a temporary name and renamed
  if (!cv::imencode(".png", img, png, params)) throw std::runtime_error(path + ": cannot encode PNG");
  writeFileAtomically(path, [&](std::ostream& o) {
    o.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  });
}

void DatasetWriter::writeFrame(const RgbdFrame& f, const cv::Mat* segment) {
  checkIncreasing("RGB-D", n_rgbd_, last_rgbd_, f.t_ns);
  const cv::Size size(calib_.cam.width, calib_.cam.height);
  if (f.rgb.type() != CV_8UC3 || f.rgb.size() != size)
    throw std::invalid_argument("DatasetWriter: rgb must be CV_8UC3 of the calibration's size");
  if (f.depth.type() != CV_16UC1 || f.depth.size() != size)
    throw std::invalid_argument("DatasetWriter: depth must be CV_16UC1 (mm) of the calibration's size");
  if (segment && ((segment->type() != CV_8UC1 && segment->type() != CV_16UC1) ||
                  segment->size() != size))
    throw std::invalid_argument("DatasetWriter: segment must be CV_8UC1 or CV_16UC1 of the calibration's size");
  const std::string name = dataset::imageName(f.t_ns);
  const std::string rgb = std::string(dataset::kRgbDir) + "/" + name;
  const std::string depth = std::string(dataset::kDepthDir) + "/" + name;
  std::string seg;
  writePng(rgb, f.rgb);
  writePng(depth, f.depth);
  if (segment) {
    seg = std::string(dataset::kSegmentDir) + "/" + name;
    std::error_code ec;
    fs::create_directories(fs::path(dir_) / dataset::kSegmentDir, ec);
    writePng(seg, *segment);
    ++n_segment_;
  }
  rgbd_->stream() << f.t_ns << ',' << rgb << ',' << depth << ',' << seg << '\n';
  noteTime(f.t_ns);
  last_rgbd_ = f.t_ns;
  ++n_rgbd_;
}

void DatasetWriter::writeTruth(const std::vector<TruthSample>& truth) {
  checkOpen();
  TumWriter out((fs::path(dir_) / dataset::kTruthFile).string());  // streamed: no copy
  for (const auto& s : truth) out.add({toSec(s.t_ns), s.T_w_b});
  out.commit();
  n_truth_ = truth.size();
}

void DatasetWriter::writeFaults(const std::vector<FaultEvent>& faults) {
  checkOpen();
  writeFileAtomically((fs::path(dir_) / dataset::kFaultsFile).string(), [&](std::ostream& o) {
    for (const auto& f : faults)
      o << nlohmann::json{{"type", f.type}, {"start", f.start_s}, {"end", f.end_s}}.dump() << '\n';
  });
  n_faults_ = faults.size();
}

void DatasetWriter::finish() {
  checkOpen();
  for (auto* s : {&imu_, &wheel_, &rgbd_, &gnss_})
    if (*s) (*s)->commit();  // throws std::runtime_error when writing failed (disk full?)
  nlohmann::json j;
  j["format"] = dataset::kFormatName;
  j["version"] = dataset::kVersion;
  j["counts"] = {{"imu", n_imu_},         {"wheel", n_wheel_}, {"rgbd", n_rgbd_},
                 {"segment", n_segment_}, {"gnss", n_gnss_},   {"truth", n_truth_},
                 {"faults", n_faults_}};
  if (n_gnss_ > 0)
    writeGnssObs((fs::path(dir_) / dataset::kGnssObsFile).string(), gnss_epochs_,
                 gnss_approx_ecef_, gnss_rate_hz_);
  j["t_first_ns"] = t_first_;
  j["t_last_ns"] = t_last_;
  j["duration_s"] = toSec(t_last_ - t_first_);
  j["tie_order"] = {"imu", "wheel", "rgbd", "gnss"};
  writeFileAtomically((fs::path(dir_) / dataset::kManifestFile).string(),
                      [&](std::ostream& o) { o << j.dump(2) << '\n'; });
  finished_ = true;
}

}  // namespace gf::sim
