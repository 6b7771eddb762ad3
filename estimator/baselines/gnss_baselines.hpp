// GNSS baselines for the ENU comparison (issue #8):
//   "spp"        single-point positions of every epoch (estimator/gnss/spp), antenna moved to
//                the IMU with the heading of the course over ground (identity until moving);
//   "spp_loose"  a loosely-coupled fusion: planar EKF [east, north, yaw] predicted by the wheel
//                odometer (speed + yaw rate) and updated with SPP east/north fixes (with the
//                antenna lever arm); yaw from the first 5 m of travel; height low-passed SPP.
// Both need the navigation data and the ENU origin (setNavigation) before data arrive; without
// them they output nothing. Output frame (exception to baseline.hpp): T_enu_i, ENU about the
// origin (the simulator's world frame), not re-anchored at the first pose.
#pragma once

#include <memory>

#include <Eigen/Core>

#include "estimator/baselines/baseline.hpp"
#include "estimator/gnss/ephemeris.hpp"
#include "estimator/gnss/spp.hpp"

namespace gf {

class GnssBaseline : public Baseline {
 public:
  /// origin_ecef: ENU origin (m); p_i_a: antenna in the IMU frame (m).
  void setNavigation(std::shared_ptr<const gnss::NavData> nav, const Eigen::Vector3d& origin_ecef,
                     const Eigen::Vector3d& p_i_a);

 protected:
  /// SPP of the epoch as the antenna position in ENU (m); false without a valid fix.
  bool fixEnu(const GnssEpoch& e, Eigen::Vector3d* enu, double* sigma_h_m);

  std::shared_ptr<const gnss::NavData> nav_;
  Eigen::Vector3d origin_ecef_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_enu_ecef_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_i_a_ = Eigen::Vector3d::Zero();
  gnss::SppOptions spp_opt_;
  std::vector<StampedPose> traj_;
};

class SppBaseline : public GnssBaseline {
 public:
  explicit SppBaseline(const Calibration&) {}
  std::string name() const override { return "spp"; }
  void feed(const Measurement& m) override;
  std::vector<StampedPose> trajectory() const override { return traj_; }

 private:
  Eigen::Vector3d last_enu_ = Eigen::Vector3d::Zero();
  double yaw_ = 0;
  bool have_last_ = false;
};

class LooseSppFusion : public GnssBaseline {
 public:
  explicit LooseSppFusion(const Calibration& calib);
  std::string name() const override { return "spp_loose"; }
  void feed(const Measurement& m) override;
  std::vector<StampedPose> trajectory() const override { return traj_; }

 private:
  void predict(const WheelSample& s);
  void update(const Eigen::Vector3d& enu, double sigma_h, TimeNs t);
  void tryInit(const Eigen::Vector3d& enu);
  void output(TimeNs t);

  Calibration calib_;
  Eigen::Vector3d x_ = Eigen::Vector3d::Zero();   // east (m), north (m), yaw (rad) of frame o
  Eigen::Matrix3d P_ = Eigen::Matrix3d::Identity();
  double height_ = 0;                              // wheel-frame height, low-passed, m
  bool initialized_ = false;
  // Dead reckoning before the init: local (x, y, theta) since the first fix, and that fix.
  Eigen::Vector3d dr_ = Eigen::Vector3d::Zero();
  bool have_first_ = false;
  Eigen::Vector3d first_enu_ = Eigen::Vector3d::Zero();
  WheelSample last_wheel_;
  bool have_wheel_ = false;
};

}  // namespace gf
