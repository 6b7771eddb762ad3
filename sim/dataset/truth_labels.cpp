#include "sim/dataset/truth_labels.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "estimator/io/atomic_file.hpp"
#include "estimator/io/dataset_format.hpp"
#include "estimator/io/tum.hpp"
#include "estimator/io/tum_writer.hpp"
#include "sim/faults/fault_params.hpp"

namespace gf::sim {
namespace fs = std::filesystem;
namespace {

using dataset::formatDouble;

bool activeAt(const FaultEvent& f, double t_s) { return t_s >= f.start_s && t_s < f.end_s; }

}  // namespace

bool cameraDegradedAt(double t_s, const std::vector<FaultEvent>& faults) {
  static const char* types[] = {"occlusion", "darkness", "motion_blur", "light_change",
                                "camera_dropout"};
  for (const FaultEvent& f : faults)
    for (const char* ty : types)
      if (f.type == ty && activeAt(f, t_s)) return true;
  return false;
}

bool wheelSlipped(const WheelTruthSample& w, double slip) {
  for (int k = 0; k < 2; ++k) {
    if (w.contact[k] && std::abs(w.rim_mps[k] - w.ground_mps[k]) > slip) return true;
    if (w.contact[k] && std::abs(w.lateral_mps[k]) > slip) return true;
    if (!w.contact[k] && std::abs(w.rim_mps[k]) > slip) return true;
  }
  return false;
}

bool wheelFaultAt(double t_s, const std::vector<FaultEvent>& faults, bool physical_truth) {
  for (const FaultEvent& f : faults)
    if (invalidatesWheelOdometry(f.type) && !(physical_truth && isPhysicalFault(f.type)) &&
        activeAt(f, t_s))
      return true;
  return false;
}

bool stillSample(const TruthSample& s, const LabelOptions& opt) {
  return s.v_w.norm() < opt.still_speed_mps && s.omega_b.norm() < opt.still_rate_dps * M_PI / 180.0;
}

void writeLabelRow(std::ostream& o, TimeNs t, int stream, bool stationary, bool wheel_invalid,
                   bool camera_degraded) {
  o << t << ',' << (stream == 0 ? "wheel" : "rgbd") << ',' << (stationary ? 1 : 0) << ','
    << (wheel_invalid ? 1 : 0) << ',' << (camera_degraded ? 1 : 0) << '\n';
}

FrameTruthWriter::FrameTruthWriter(const std::string& dir, const Calibration& calib)
    : T_b_i_(calib.T_b_i),
      T_b_c_(calib.T_b_i * calib.T_i_c),
      cam_((fs::path(dir) / "groundtruth_cam.tum").string()),
      imu_((fs::path(dir) / "groundtruth_imu.tum").string()) {}

void FrameTruthWriter::add(const TruthSample& s) {
  cam_.add({toSec(s.t_ns), s.T_w_b * T_b_c_});
  imu_.add({toSec(s.t_ns), s.T_w_b * T_b_i_});
}

void FrameTruthWriter::commit() {
  cam_.commit();
  imu_.commit();
}

void writeFrameTruth(const std::string& dir, const std::vector<TruthSample>& truth,
                     const Calibration& calib) {
  FrameTruthWriter w(dir, calib);
  for (const TruthSample& s : truth) w.add(s);
  w.commit();
}

void writeWheelTruth(const std::string& path, const std::vector<WheelTruthSample>& wheels) {
  writeFileAtomically(path, [&](std::ostream& o) {
    o << "t_ns,rim_left_mps,ground_left_mps,contact_left,rim_right_mps,ground_right_mps,"
         "contact_right,lateral_left_mps,lateral_right_mps\n";
    for (const WheelTruthSample& w : wheels) {
      o << w.t_ns;
      for (int k = 0; k < 2; ++k)
        o << ',' << formatDouble(w.rim_mps[k]) << ',' << formatDouble(w.ground_mps[k]) << ','
          << (w.contact[k] ? 1 : 0);
      for (int k = 0; k < 2; ++k) o << ',' << formatDouble(w.lateral_mps[k]);
      o << '\n';
    }
  });
}

bool stationaryAt(const std::vector<TruthSample>& truth, TimeNs t, const LabelOptions& opt) {
  auto it = std::upper_bound(truth.begin(), truth.end(), t,
                             [](TimeNs x, const TruthSample& s) { return x < s.t_ns; });
  if (it == truth.begin()) return false;
  return stillSample(*std::prev(it), opt);
}

bool wheelInvalidAt(TimeNs t, const std::vector<FaultEvent>& faults,
                    const std::vector<WheelTruthSample>& wheels, const LabelOptions& opt) {
  if (wheelFaultAt(toSec(t), faults, !wheels.empty())) return true;
  const TimeNs t0 = t - toNs(opt.wheel_period_s);
  auto it = std::upper_bound(wheels.begin(), wheels.end(), t0,
                             [](TimeNs x, const WheelTruthSample& w) { return x < w.t_ns; });
  for (; it != wheels.end() && it->t_ns <= t; ++it)
    if (wheelSlipped(*it, opt.slip_mps)) return true;
  return false;
}

void writeLabels(const std::string& path, const LabelTimes& times,
                 const std::vector<TruthSample>& truth, const std::vector<FaultEvent>& faults,
                 const std::vector<WheelTruthSample>& wheels, const LabelOptions& opt) {
  std::vector<std::pair<TimeNs, int>> rows;  // (t, 0 = wheel, 1 = rgbd)
  for (TimeNs t : times.wheel) rows.emplace_back(t, 0);
  for (TimeNs t : times.rgbd) rows.emplace_back(t, 1);
  std::stable_sort(rows.begin(), rows.end());
  writeFileAtomically(path, [&](std::ostream& o) {
    o << labelsHeader();
    for (const auto& [t, stream] : rows)
      writeLabelRow(o, t, stream, stationaryAt(truth, t, opt), wheelInvalidAt(t, faults, wheels, opt),
                    cameraDegradedAt(toSec(t), faults));
  });
}

void writeFaultTimeline(const std::string& path, const std::vector<FaultEvent>& faults) {
  writeFileAtomically(path, [&](std::ostream& o) {
    for (const FaultEvent& f : faults) {
      nlohmann::json params = nlohmann::json::object();
      for (const auto& [k, v] : f.params) params[k] = v;
      o << nlohmann::json{{"type", f.type}, {"start", f.start_s}, {"end", f.end_s},
                          {"params", params}, {"truth", f.truth}}
               .dump()
        << '\n';
    }
  });
}

}  // namespace gf::sim
