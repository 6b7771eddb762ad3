#include "estimator/baselines/imu_wheel_eskf.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace gf {
namespace {

// Error-state block offsets.
constexpr int kP = 0, kV = 3, kTh = 6, kBa = 9, kBg = 12;

}  // namespace

ImuWheelEskf::ImuWheelEskf(const Calibration& calib, EskfOptions opt)
    : calib_(calib), opt_(opt), gravity_w_(0.0, 0.0, -calib.gravity) {
  if (opt_.init_imu_samples < 1) opt_.init_imu_samples = 1;
}

void ImuWheelEskf::feed(const Measurement& m) {
  if (const auto* s = std::get_if<ImuSample>(&m)) onImu(*s);
  if (const auto* s = std::get_if<WheelSample>(&m)) onWheel(*s);
}

void ImuWheelEskf::onImu(const ImuSample& s) {
  if (!initialized_) {
    init_imu_.push_back(s);
    if (static_cast<int>(init_imu_.size()) > opt_.init_imu_samples) init_imu_.erase(init_imu_.begin());
    last_imu_ = s;
    tryInitialize();
    return;
  }
  propagate(s.t_ns, last_imu_, s);
  last_imu_ = s;
  baseline_detail::appendPose(traj_, s.t_ns, Pose(x_.q, x_.p));
}

void ImuWheelEskf::onWheel(const WheelSample& s) {
  const double interval_s = have_wheel_ ? toSec(s.t_ns - last_wheel_.t_ns) : 0.0;
  last_wheel_ = s;
  have_wheel_ = true;
  if (!initialized_) return tryInitialize();
  if (s.t_ns > t_state_) propagate(s.t_ns, last_imu_, last_imu_);  // hold the latest reading
  const bool still = std::abs(s.v_mps) < opt_.zupt_speed_mps &&
                     std::abs(s.omega_radps) < opt_.zupt_rate_radps;
  if (opt_.zupt && still)
    zeroMotionUpdate();
  else
    wheelUpdate(s, interval_s);
  gyro_integral_.setZero();
  gyro_integral_s_ = 0;
  baseline_detail::appendPose(traj_, s.t_ns, Pose(x_.q, x_.p));
}

void ImuWheelEskf::tryInitialize() {
  if (static_cast<int>(init_imu_.size()) < opt_.init_imu_samples || !have_wheel_) return;
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), f = Eigen::Vector3d::Zero();
  for (const auto& s : init_imu_) {
    w += s.gyro / static_cast<double>(init_imu_.size());
    f += s.acc / static_cast<double>(init_imu_.size());
  }
  const bool still = std::abs(last_wheel_.v_mps) < opt_.zupt_speed_mps &&
                     std::abs(last_wheel_.omega_radps) < opt_.zupt_rate_radps;
  if (still) x_.bg = w;  // standing still: the mean gyro reading is the bias
  const Eigen::Vector3d w_true = w - x_.bg;
  // IMU velocity in the IMU frame from the wheel speed (rigid lever arm p_i_o).
  const Eigen::Vector3d v_i =
      still ? Eigen::Vector3d::Zero()
            : Eigen::Vector3d(calib_.T_i_o.q * Eigen::Vector3d(last_wheel_.v_mps, 0, 0) -
                              w_true.cross(calib_.T_i_o.p));
  // Constant body-frame velocity: f = w x v_i - R^T g, so gravity-up is f - w x v_i.
  x_.q = baseline_detail::attitudeFromGravity(f - w_true.cross(v_i));
  x_.v = x_.q * v_i;
  x_.p.setZero();
  const Eigen::Matrix3d R = x_.q.toRotationMatrix();
  const Eigen::Vector3d att_var_w(opt_.init_tilt_std_rad * opt_.init_tilt_std_rad,
                                  opt_.init_tilt_std_rad * opt_.init_tilt_std_rad,
                                  opt_.init_yaw_std_rad * opt_.init_yaw_std_rad);
  P_.setZero();
  P_.block<3, 3>(kP, kP) = 1e-12 * Eigen::Matrix3d::Identity();
  P_.block<3, 3>(kV, kV) = opt_.init_vel_std_mps * opt_.init_vel_std_mps * Eigen::Matrix3d::Identity();
  P_.block<3, 3>(kTh, kTh) = R.transpose() * att_var_w.asDiagonal() * R;  // world -> local
  P_.block<3, 3>(kBa, kBa) = opt_.init_ba_std * opt_.init_ba_std * Eigen::Matrix3d::Identity();
  P_.block<3, 3>(kBg, kBg) = opt_.init_bg_std * opt_.init_bg_std * Eigen::Matrix3d::Identity();
  t_state_ = last_imu_.t_ns;
  initialized_ = true;
  init_imu_.clear();
  baseline_detail::appendPose(traj_, t_state_, Pose(x_.q, x_.p));
}

void ImuWheelEskf::propagate(TimeNs t, const ImuSample& a, const ImuSample& b) {
  const double dt = toSec(t - t_state_);
  if (dt <= 0) return;
  const Eigen::Vector3d w = 0.5 * (a.gyro + b.gyro) - x_.bg;  // mid-point rate
  const Eigen::Vector3d fa = a.acc - x_.ba, fb = b.acc - x_.ba;
  const Eigen::Matrix3d R0 = x_.q.toRotationMatrix();
  const Eigen::Quaterniond q1 = (x_.q * expSO3(w * dt)).normalized();
  const Eigen::Vector3d acc_w = 0.5 * (R0 * fa + q1.toRotationMatrix() * fb) + gravity_w_;
  x_.p += x_.v * dt + 0.5 * acc_w * dt * dt;
  x_.v += acc_w * dt;
  x_.q = q1;
  gyro_integral_ += 0.5 * (a.gyro + b.gyro) * dt;
  gyro_integral_s_ += dt;
  // Error-state transition F = I + A dt (rotation block exact) and process noise.
  const Eigen::Vector3d f = 0.5 * (fa + fb);
  Mat15 F = Mat15::Identity();
  F.block<3, 3>(kP, kV) = Eigen::Matrix3d::Identity() * dt;
  F.block<3, 3>(kV, kTh) = -R0 * skew(f) * dt;
  F.block<3, 3>(kV, kBa) = -R0 * dt;
  F.block<3, 3>(kTh, kTh) = expSO3(w * dt).toRotationMatrix().transpose();
  F.block<3, 3>(kTh, kBg) = -Eigen::Matrix3d::Identity() * dt;
  Mat15 Q = Mat15::Zero();
  const Eigen::Matrix3d I3 = Eigen::Matrix3d::Identity();
  Q.block<3, 3>(kV, kV) = calib_.acc_n * calib_.acc_n * dt * I3;
  Q.block<3, 3>(kTh, kTh) = calib_.gyr_n * calib_.gyr_n * dt * I3;
  Q.block<3, 3>(kBa, kBa) = calib_.acc_w * calib_.acc_w * dt * I3;
  Q.block<3, 3>(kBg, kBg) = calib_.gyr_w * calib_.gyr_w * dt * I3;
  P_ = F * P_ * F.transpose() + Q;
  t_state_ = t;
}

template <int M>
void ImuWheelEskf::update(const Eigen::Matrix<double, M, 1>& residual,
                          const Eigen::Matrix<double, M, 15>& H,
                          const Eigen::Matrix<double, M, 1>& sigma) {
  const Eigen::Matrix<double, M, M> Rn = sigma.cwiseAbs2().asDiagonal();
  const Eigen::Matrix<double, M, M> S = H * P_ * H.transpose() + Rn;
  const Eigen::Matrix<double, 15, M> K = P_ * H.transpose() * S.inverse();
  const Eigen::Matrix<double, 15, 1> dx = K * residual;
  const Mat15 IKH = Mat15::Identity() - K * H;
  P_ = IKH * P_ * IKH.transpose() + K * Rn * K.transpose();  // Joseph form
  P_ = 0.5 * (P_ + P_.transpose()).eval();
  x_.p += dx.template segment<3>(kP);
  x_.v += dx.template segment<3>(kV);
  x_.q = (x_.q * expSO3(dx.template segment<3>(kTh))).normalized();
  x_.ba += dx.template segment<3>(kBa);
  x_.bg += dx.template segment<3>(kBg);
}

void ImuWheelEskf::wheelUpdate(const WheelSample& s, double interval_s) {
  const Eigen::Matrix3d Rt = x_.q.toRotationMatrix().transpose();  // R_i_w
  const Eigen::Matrix3d R_o_i = calib_.T_i_o.R().transpose();
  const Eigen::Vector3d& p_i_o = calib_.T_i_o.p;
  const Eigen::Vector3d w = last_imu_.gyro - x_.bg;
  const Eigen::Vector3d v_i = Rt * x_.v;  // IMU velocity in the IMU frame
  Eigen::Vector3d v_o = R_o_i * (v_i + w.cross(p_i_o));
  const bool mean = opt_.wheel_interval_mean && interval_s > 0 && gyro_integral_s_ > 0;
  if (mean) {  // the sample is the mean over the interval: velocity half an interval ago
    const Eigen::Vector3d dv_i = (last_imu_.acc - x_.ba) + Rt * gravity_w_ - w.cross(v_i);
    v_o -= 0.5 * interval_s * (R_o_i * dv_i);
  }
  Eigen::Matrix<double, 4, 15> H = Eigen::Matrix<double, 4, 15>::Zero();
  H.block<3, 3>(0, kV) = R_o_i * Rt;
  H.block<3, 3>(0, kTh) = R_o_i * skew(v_i);
  H.block<3, 3>(0, kBg) = R_o_i * skew(p_i_o);
  Eigen::Matrix<double, 4, 1> r, sigma;
  r << s.v_mps - v_o.x(), -v_o.y(), -v_o.z(), 0.0;
  sigma << calib_.wheel_v_n, opt_.nhc_std_mps, opt_.nhc_std_mps, 1.0;
  if (!opt_.use_wheel_yaw_rate) {
    update<3>(r.head<3>(), H.topRows<3>(), sigma.head<3>());
    return;
  }
  // Yaw rate about the wheel z axis from the bias-corrected gyro (mean over the interval).
  const Eigen::Vector3d w_cmp = mean ? Eigen::Vector3d(gyro_integral_ / gyro_integral_s_ - x_.bg) : w;
  const double gyro_sample_std = calib_.gyr_n * std::sqrt(calib_.imu_rate_hz);
  r(3) = s.omega_radps - (R_o_i * w_cmp).z();
  H.block<1, 3>(3, kBg) = -R_o_i.row(2);
  sigma(3) = std::hypot(calib_.wheel_w_n, gyro_sample_std);
  update<4>(r, H, sigma);
}

void ImuWheelEskf::zeroMotionUpdate() {
  Eigen::Matrix<double, 6, 15> H = Eigen::Matrix<double, 6, 15>::Zero();
  H.block<3, 3>(0, kV) = Eigen::Matrix3d::Identity();
  H.block<3, 3>(3, kBg) = -Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, 6, 1> r, sigma;
  r << -x_.v, -(last_imu_.gyro - x_.bg);
  const double gyro_sample_std = calib_.gyr_n * std::sqrt(calib_.imu_rate_hz);
  sigma << Eigen::Vector3d::Constant(opt_.zupt_std_mps), Eigen::Vector3d::Constant(gyro_sample_std);
  update<6>(r, H, sigma);
}

}  // namespace gf
