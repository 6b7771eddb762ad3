// Measurement types: the estimator's public input interface.
// The simulator and the dataset reader produce exactly these structs; a real robot's driver
// would too. Timestamps are integer nanoseconds on the scenario (or sensor) clock.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace gf {

using TimeNs = std::int64_t;  // nanoseconds

inline double toSec(TimeNs t) { return static_cast<double>(t) * 1e-9; }
inline TimeNs toNs(double s) { return static_cast<TimeNs>(s * 1e9 + (s >= 0 ? 0.5 : -0.5)); }

/// One IMU reading, in the IMU frame.
struct ImuSample {
  TimeNs t_ns = 0;
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();  // angular rate, rad/s
  Eigen::Vector3d acc = Eigen::Vector3d::Zero();   // specific force (includes -gravity), m/s^2
};

/// One wheel-odometer reading: body velocity from differenced encoder ticks, wheel frame.
struct WheelSample {
  TimeNs t_ns = 0;
  double v_mps = 0.0;        // forward speed along wheel-frame x, m/s
  double omega_radps = 0.0;  // yaw rate about wheel-frame z, rad/s
  std::int64_t ticks_left = 0;   // cumulative encoder count, left wheel
  std::int64_t ticks_right = 0;  // cumulative encoder count, right wheel
};

/// One registered RGB-D frame.
struct RgbdFrame {
  TimeNs t_ns = 0;
  cv::Mat rgb;    // CV_8UC3, BGR (OpenCV order), H x W
  cv::Mat depth;  // CV_16UC1, millimetres along the optical axis, 0 = invalid, registered to rgb
};

enum class GnssSystem : std::uint8_t { GPS, Galileo, BeiDou, GLONASS, QZSS };

/// One satellite's observation in a GNSS epoch.
struct GnssObservation {
  GnssSystem sys = GnssSystem::GPS;
  int prn = 0;
  double pseudorange_m = 0.0;   // m
  double doppler_hz = 0.0;      // Hz (RINEX sign: positive when approaching)
  double cn0_dbhz = 0.0;        // carrier-to-noise density, dB-Hz
  double pr_std_m = 0.0;        // receiver-reported pseudorange std, m
  double dopp_std_hz = 0.0;     // receiver-reported Doppler std, Hz
  int lock_count = 0;           // consecutive epochs tracked
  double frequency_hz = 1575.42e6;
};

/// All observations of one receiver epoch. t_ns is on the scenario clock; gps_time_s is the
/// receiver's GPS time of week-continuous time (s since the GPS epoch) for orbit evaluation.
struct GnssEpoch {
  TimeNs t_ns = 0;
  double gps_time_s = 0.0;
  std::vector<GnssObservation> obs;
};

using Measurement = std::variant<ImuSample, WheelSample, RgbdFrame, GnssEpoch>;

/// Time of any measurement.
inline TimeNs timeOf(const Measurement& m) {
  return std::visit([](const auto& x) { return x.t_ns; }, m);
}

}  // namespace gf
