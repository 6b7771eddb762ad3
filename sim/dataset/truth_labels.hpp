// Ground-truth files next to a recording or a run (layout: docs/dataset-format.md):
//   groundtruth_cam.tum   T_w_c of the camera optical frame (x right, y down, z forward), TUM
//   groundtruth_imu.tum   T_w_i of the IMU frame, TUM (both from the body truth at physics
//                         rate and the model's true extrinsics, which calibration.yaml holds)
//   wheel_truth.csv       per-wheel rim speed vs ground speed and contact, every 10 ms
//   labels.csv            per wheel sample and per camera frame: robot stationary, wheel
//                         odometry invalid, camera degraded (definitions at writeLabels)
//   faults.jsonl          the fault timeline with parameters and the truth each fault implies
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "estimator/io/tum_writer.hpp"
#include "estimator/types/calibration.hpp"
#include "sim/simulator.hpp"

namespace gf::sim {

/// Thresholds of the labels.
struct LabelOptions {
  double still_speed_mps = 0.01;    // stationary: body speed below this, m/s
  double still_rate_dps = 0.5;      // ... and angular rate below this, deg/s
  double slip_mps = 0.05;           // wheel invalid: |rim - ground| above this on a wheel, m/s
  double wheel_period_s = 0.04;     // wheel truth looked at over (t - period, t], s
};

/// Times of the labelled samples (ns, each list increasing).
struct LabelTimes {
  std::vector<TimeNs> wheel;  // wheel samples
  std::vector<TimeNs> rgbd;   // camera frames
};

/// groundtruth_cam.tum and groundtruth_imu.tum in `dir`, written sample by sample (temporary
/// names until commit(): long runs keep nothing in memory). Throws std::runtime_error on I/O.
class FrameTruthWriter {
 public:
  FrameTruthWriter(const std::string& dir, const Calibration& calib);
  void add(const TruthSample& s);
  void commit();

 private:
  Pose T_b_i_, T_b_c_;  // IMU and camera optical frame in the body
  TumWriter cam_, imu_;
};

/// The same for a whole truth history (FrameTruthWriter over every sample, committed).
void writeFrameTruth(const std::string& dir, const std::vector<TruthSample>& truth,
                     const Calibration& calib);

/// wheel_truth.csv: t_ns,rim_left_mps,ground_left_mps,contact_left,rim_right_mps,
/// ground_right_mps,contact_right (contact 1/0).
void writeWheelTruth(const std::string& path, const std::vector<WheelTruthSample>& wheels);

/// labels.csv: t_ns,stream,stationary,wheel_invalid,camera_degraded (0/1), one row per wheel
/// sample ("wheel") and camera frame ("rgbd"), in time order (wheel first on ties).
///   stationary       the body truth at (or just before) t: speed < still_speed_mps and
///                    angular rate < still_rate_dps
///   wheel_invalid    a wheel in contact slipped along or skidded across its heading by more
///                    than slip_mps, or a wheel turned (rim speed > slip_mps) out of contact,
///                    in (t - wheel_period_s, t]; or a sensor fault invalidating wheel
///                    odometry (wheel_dropout, wheel_noise_burst) is active at t. Physical
///                    faults (isPhysicalFault) count only through what the wheels did; without
///                    wheel truth their declared windows stand in.
///   camera_degraded  occlusion, darkness, motion_blur, light_change or camera_dropout active
void writeLabels(const std::string& path, const LabelTimes& times,
                 const std::vector<TruthSample>& truth, const std::vector<FaultEvent>& faults,
                 const std::vector<WheelTruthSample>& wheels, const LabelOptions& opt = {});

/// faults.jsonl: {"type","start","end","params":{..},"truth":".."} per line (start/end in s).
void writeFaultTimeline(const std::string& path, const std::vector<FaultEvent>& faults);

/// Label functions (exposed for tests and for LabelStream, label_stream.hpp).
bool stillSample(const TruthSample& s, const LabelOptions& opt = {});  // the stationary rule
bool wheelSlipped(const WheelTruthSample& w, double slip_mps);           // one wheel-truth sample
/// An invalidating fault is active at t_s; physical_truth: physical faults do not count (the
/// wheel truth says what they did).
bool wheelFaultAt(double t_s, const std::vector<FaultEvent>& faults, bool physical_truth);
bool cameraDegradedAt(double t_s, const std::vector<FaultEvent>& faults);
/// One labels.csv row (stream 0 = wheel, 1 = rgbd).
void writeLabelRow(std::ostream& o, TimeNs t, int stream, bool stationary, bool wheel_invalid,
                   bool camera_degraded);
inline const char* labelsHeader() { return "t_ns,stream,stationary,wheel_invalid,camera_degraded\n"; }
bool stationaryAt(const std::vector<TruthSample>& truth, TimeNs t, const LabelOptions& opt = {});
bool wheelInvalidAt(TimeNs t, const std::vector<FaultEvent>& faults,
                    const std::vector<WheelTruthSample>& wheels, const LabelOptions& opt = {});

}  // namespace gf::sim
