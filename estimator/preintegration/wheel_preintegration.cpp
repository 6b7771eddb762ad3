// Mid-point wheel-odometer preintegration and IMU-gyro interpolation for the wheel frame.
#include "estimator/preintegration/wheel_preintegration.hpp"

#include <algorithm>
#include <stdexcept>

#include "estimator/preintegration/so3_jacobian.hpp"

namespace gf {
namespace {
using Mat3 = Eigen::Matrix3d;
}  // namespace

WheelPreintegration::WheelPreintegration(const WheelSample& s0, const WheelPreintegrationOptions& opt)
    : opt_(opt), t_last_ns_(s0.t_ns), v_prev_(s0.v_mps), w_prev_(0.0, 0.0, s0.omega_radps) {
  if (opt_.use_imu_gyro) {
    throw std::logic_error("WheelPreintegration: use_imu_gyro needs the gyro rate at the first sample");
  }
}

WheelPreintegration::WheelPreintegration(const WheelSample& s0, const Eigen::Vector3d& w0_o,
                                         const WheelPreintegrationOptions& opt)
    : opt_(opt), t_last_ns_(s0.t_ns), v_prev_(s0.v_mps), w_prev_(w0_o) {}

void WheelPreintegration::push(const WheelSample& s) {
  if (opt_.use_imu_gyro) throw std::logic_error("WheelPreintegration::push: use_imu_gyro needs the gyro rate");
  push(s, Eigen::Vector3d(0.0, 0.0, s.omega_radps));
}

void WheelPreintegration::push(const WheelSample& s, const Eigen::Vector3d& w_o) {
  const double dt = toSec(s.t_ns - t_last_ns_);
  pushRates(dt, s.v_mps, w_o);
  t_last_ns_ = s.t_ns;
}

// Error state [dp, dtheta] (dtheta right-perturbed); noise [n_u (3, body velocity), n_w (3)].
void WheelPreintegration::pushRates(double dt, double v, const Eigen::Vector3d& w_o) {
  if (!(dt > 0.0)) throw std::invalid_argument("WheelPreintegration: dt must be > 0");
  const Eigen::Vector3d w = 0.5 * (w_prev_ + w_o);
  const Eigen::Vector3d phi = w * dt;
  const Eigen::Quaterniond dq = expSO3(phi);
  const Mat3 R0 = delta_q_.toRotationMatrix();
  const Eigen::Quaterniond q1 = (delta_q_ * dq).normalized();
  const Mat3 R1 = q1.toRotationMatrix();
  const Eigen::Vector3d u0(v_prev_, 0.0, 0.0), u1(v, 0.0, 0.0);

  const Mat3 dRt = dq.toRotationMatrix().transpose();
  const Mat3 Jr = rightJacobianSO3(phi);
  Mat6 F = Mat6::Identity();
  F.block<3, 3>(0, 3) = -0.5 * dt * (R0 * skew(u0) + R1 * skew(u1) * dRt);
  F.block<3, 3>(3, 3) = dRt;
  Eigen::Matrix<double, 6, 6> G = Eigen::Matrix<double, 6, 6>::Zero();
  G.block<3, 3>(0, 0) = 0.5 * dt * (R0 + R1);
  G.block<3, 3>(0, 3) = -0.5 * dt * R1 * skew(u1) * Jr * dt;
  G.block<3, 3>(3, 3) = Jr * dt;
  Eigen::Matrix<double, 6, 1> q;
  q.head<3>() << opt_.v_n * opt_.v_n, opt_.v_lat_n * opt_.v_lat_n, opt_.v_lat_n * opt_.v_lat_n;
  if (opt_.use_imu_gyro) {
    // Gyro z replaces the yaw rate; roll/pitch keep the planar wheel noise.
    q.tail<3>() << opt_.w_rp_n * opt_.w_rp_n, opt_.w_rp_n * opt_.w_rp_n, opt_.gyr_n * opt_.gyr_n / dt;
  } else {
    q.tail<3>() << opt_.w_rp_n * opt_.w_rp_n, opt_.w_rp_n * opt_.w_rp_n, opt_.w_n * opt_.w_n;
  }
  covariance_ = F * covariance_ * F.transpose() + G * q.asDiagonal() * G.transpose();

  delta_p_ += 0.5 * dt * (R0 * u0 + R1 * u1);
  delta_q_ = q1;
  sum_dt_ += dt;
  v_prev_ = v;
  w_prev_ = w_o;
}

WheelPreintegration::Mat6 WheelPreintegration::sqrtInformation() const {
  const Mat6 cov = 0.5 * (covariance_ + covariance_.transpose()) + 1e-8 * Mat6::Identity();
  const Mat6 info = cov.llt().solve(Mat6::Identity());
  return Eigen::LLT<Mat6>(0.5 * (info + info.transpose())).matrixU();
}

Eigen::Vector3d interpolateGyro(const std::vector<ImuSample>& imu, TimeNs t_ns) {
  if (imu.empty()) throw std::invalid_argument("interpolateGyro: no IMU samples");
  if (t_ns <= imu.front().t_ns) return imu.front().gyro;
  if (t_ns >= imu.back().t_ns) return imu.back().gyro;
  // First sample with time >= t_ns; its predecessor is strictly earlier.
  const auto hi = std::lower_bound(imu.begin(), imu.end(), t_ns,
                                   [](const ImuSample& s, TimeNs t) { return s.t_ns < t; });
  const auto lo = hi - 1;
  const double s = static_cast<double>(t_ns - lo->t_ns) / static_cast<double>(hi->t_ns - lo->t_ns);
  return (1.0 - s) * lo->gyro + s * hi->gyro;
}

Eigen::Vector3d imuGyroInWheel(const std::vector<ImuSample>& imu, TimeNs t_ns, const Eigen::Vector3d& bg,
                               const Eigen::Quaterniond& q_i_o) {
  return q_i_o.normalized().conjugate() * (interpolateGyro(imu, t_ns) - bg);
}

}  // namespace gf
