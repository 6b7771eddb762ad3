// IMU-wheel error-state Kalman filter (the classic loosely coupled baseline).
//
// Nominal state (IMU frame i in world w, z up): p_w_i, v_w_i, q_w_i, accelerometer bias ba,
// gyro bias bg, propagated with every IMU sample (mid-point). Error state (15): dp, dv, dtheta
// (local: q = q_nom * Exp(dtheta)), dba, dbg.
// Updates, at every wheel sample:
//   - wheel velocity in the wheel frame o: v_o = [v, 0, 0], with the lateral/vertical zeros as
//     non-holonomic constraints;  v_o = R_o_i (R_w_i^T v_w_i + omega_i x p_i_o);
//   - optionally the wheel yaw rate: omega_wheel = e_z^T R_o_i (gyro - bg);
//   - optionally, when the wheels stand still, a zero-velocity + zero-rate update instead.
// Initialisation: roll/pitch from the mean of the first accelerometer readings with the
// centripetal term omega x v (gyro and wheel speed) removed; yaw 0, position 0, velocity from
// the wheel. Noise densities from gf::Calibration.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "estimator/baselines/baseline.hpp"

namespace gf {

struct EskfOptions {
  int init_imu_samples = 20;         // IMU samples averaged for the initial roll/pitch
  double nhc_std_mps = 0.05;         // non-holonomic lateral/vertical velocity std, m/s
  bool use_wheel_yaw_rate = true;    // update with the wheel yaw rate (calib.wheel_w_n)
  bool zupt = true;                  // zero-velocity + zero-rate update when the wheels are still
  double zupt_speed_mps = 1e-3;      // wheel |v| below this = still, m/s
  double zupt_rate_radps = 1e-3;     // wheel |omega| below this = still, rad/s
  double zupt_std_mps = 0.01;        // zero-velocity measurement std, m/s
  // true: a wheel sample is the mean over the interval since the previous one (differenced
  // ticks): it is compared with the mean gyro rate over that interval and with the velocity
  // half an interval ago (first order, from the current acceleration).
  bool wheel_interval_mean = true;
  double init_vel_std_mps = 0.1;     // initial velocity std, m/s
  double init_tilt_std_rad = 0.02;   // initial roll/pitch std, rad
  double init_yaw_std_rad = 1e-3;    // initial yaw std (yaw is defined 0 at the start), rad
  double init_ba_std = 0.1;          // initial accelerometer-bias std, m/s^2
  double init_bg_std = 0.02;         // initial gyro-bias std, rad/s
};

class ImuWheelEskf : public Baseline {
 public:
  using Mat15 = Eigen::Matrix<double, 15, 15>;
  struct State {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();   // p_w_i, m
    Eigen::Vector3d v = Eigen::Vector3d::Zero();   // v_w_i, m/s
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // R_w_i
    Eigen::Vector3d ba = Eigen::Vector3d::Zero();  // accelerometer bias, m/s^2 (IMU frame)
    Eigen::Vector3d bg = Eigen::Vector3d::Zero();  // gyro bias, rad/s (IMU frame)
  };

  explicit ImuWheelEskf(const Calibration& calib, EskfOptions opt = {});
  std::string name() const override { return "eskf"; }
  void feed(const Measurement& m) override;
  std::vector<StampedPose> trajectory() const override { return traj_; }

  bool initialized() const { return initialized_; }
  const State& state() const { return x_; }
  const Mat15& covariance() const { return P_; }

 private:
  void onImu(const ImuSample& s);
  void onWheel(const WheelSample& s);
  void tryInitialize();
  void propagate(TimeNs t, const ImuSample& a, const ImuSample& b);
  template <int M>
  void update(const Eigen::Matrix<double, M, 1>& residual, const Eigen::Matrix<double, M, 15>& H,
              const Eigen::Matrix<double, M, 1>& sigma);
  void wheelUpdate(const WheelSample& s, double interval_s);
  void zeroMotionUpdate();

  Calibration calib_;
  EskfOptions opt_;
  Eigen::Vector3d gravity_w_;  // (0, 0, -g)
  State x_;
  Mat15 P_ = Mat15::Zero();
  bool initialized_ = false;
  TimeNs t_state_ = 0;            // time of the nominal state
  std::vector<ImuSample> init_imu_;
  ImuSample last_imu_;
  WheelSample last_wheel_;
  bool have_wheel_ = false;
  Eigen::Vector3d gyro_integral_ = Eigen::Vector3d::Zero();  // of the raw gyro since the last wheel sample, rad
  double gyro_integral_s_ = 0;                              // time it covers, s
  std::vector<StampedPose> traj_;
};

}  // namespace gf
