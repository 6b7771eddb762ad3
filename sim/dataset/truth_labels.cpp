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

bool cameraDegradedAt(const std::vector<FaultEvent>& faults, double t_s) {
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
    if (!w.contact[k] && std::abs(w.rim_mps[k]) > slip) return true;
  }
  return false;
}

}  // namespace

void writeFrameTruth(const std::string& dir, const std::vector<TruthSample>& truth,
                     const Calibration& calib) {
  // Streamed pose by pose (a 30 min run has 1.8 M physics-rate samples: no copies).
  const Pose T_b_i = calib.T_b_i, T_b_c = calib.T_b_i * calib.T_i_c;
  TumWriter cam((fs::path(dir) / "groundtruth_cam.tum").string());
  TumWriter imu((fs::path(dir) / "groundtruth_imu.tum").string());
  for (const TruthSample& s : truth) {
    cam.add({toSec(s.t_ns), s.T_w_b * T_b_c});
    imu.add({toSec(s.t_ns), s.T_w_b * T_b_i});
  }
  cam.commit();
  imu.commit();
}

void writeWheelTruth(const std::string& path, const std::vector<WheelTruthSample>& wheels) {
  writeFileAtomically(path, [&](std::ostream& o) {
    o << "t_ns,rim_left_mps,ground_left_mps,contact_left,rim_right_mps,ground_right_mps,"
         "contact_right\n";
    for (const WheelTruthSample& w : wheels) {
      o << w.t_ns;
      for (int k = 0; k < 2; ++k)
        o << ',' << formatDouble(w.rim_mps[k]) << ',' << formatDouble(w.ground_mps[k]) << ','
          << (w.contact[k] ? 1 : 0);
      o << '\n';
    }
  });
}

bool stationaryAt(const std::vector<TruthSample>& truth, TimeNs t, const LabelOptions& opt) {
  auto it = std::upper_bound(truth.begin(), truth.end(), t,
                             [](TimeNs x, const TruthSample& s) { return x < s.t_ns; });
  if (it == truth.begin()) return false;
  const TruthSample& s = *std::prev(it);
  return s.v_w.norm() < opt.still_speed_mps &&
         s.omega_b.norm() < opt.still_rate_dps * M_PI / 180.0;
}

bool wheelInvalidAt(TimeNs t, const std::vector<FaultEvent>& faults,
                    const std::vector<WheelTruthSample>& wheels, const LabelOptions& opt) {
  const double t_s = toSec(t);
  for (const FaultEvent& f : faults)
    if (invalidatesWheelOdometry(f.type) && activeAt(f, t_s)) return true;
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
    o << "t_ns,stream,stationary,wheel_invalid,camera_degraded\n";
    for (const auto& [t, stream] : rows) {
      o << t << ',' << (stream == 0 ? "wheel" : "rgbd") << ','
        << (stationaryAt(truth, t, opt) ? 1 : 0) << ','
        << (wheelInvalidAt(t, faults, wheels, opt) ? 1 : 0) << ','
        << (cameraDegradedAt(faults, toSec(t)) ? 1 : 0) << '\n';
    }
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
