// Tip-over detection: a ground robot lies flat enough that gravity stays near its body's up
// axis. The low-passed accelerometer (specific force, which points up when the robot is not
// accelerating) far from the body's up axis for a while means the robot has been knocked over
// (fault-survival push 2000 N: 86-90 deg). Then its wheels turn in the air and a
// re-initialization would start from a pose that no ground-robot factor fits, so the estimator
// reports it (`tipped_over`), does not initialize and holds the position until `upright`.
#pragma once

#include <Eigen/Core>

#include "estimator/types/measurements.hpp"

namespace gf {

struct TiltOptions {
  double max_deg = 45.0;       // tilt above this (for hold_s) -> tipped over; <= 0: off
  double hysteresis_deg = 10;  // upright again below max_deg - hysteresis_deg (for hold_s)
  double hold_s = 0.5;         // the tilt must last this long, s
  double tau_s = 0.2;          // time constant of the accelerometer low-pass, s
  double gravity = 9.81;       // m/s^2
  double static_band = 0.5;    // samples with | |f| - g | above this share of g are skipped
};

class TiltMonitor {
 public:
  /// up_i: the body's up axis in the IMU frame (unit).
  TiltMonitor(const Eigen::Vector3d& up_i, TiltOptions opt);
  /// +1 when this sample makes the robot tipped over, -1 when upright again, else 0.
  int push(const ImuSample& s);
  bool tipped() const { return tipped_; }
  double tiltDeg() const { return tilt_deg_; }  // of the low-passed specific force

 private:
  Eigen::Vector3d up_i_;
  TiltOptions opt_;
  Eigen::Vector3d acc_lp_ = Eigen::Vector3d::Zero();
  TimeNs last_ns_ = -1;
  TimeNs since_ns_ = -1;  // start of the current run of samples voting for a change
  double tilt_deg_ = 0;
  bool tipped_ = false;
};

}  // namespace gf
