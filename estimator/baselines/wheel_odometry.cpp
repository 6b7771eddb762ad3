#include "estimator/baselines/wheel_odometry.hpp"

#include <cmath>

namespace gf {

WheelOdometry::WheelOdometry(const Calibration& calib, WheelOdometryOptions opt)
    : opt_(opt), T_o_i_(calib.T_i_o.inverse()) {
  // At the first sample T_O_o = identity, so the IMU sits at T_O_i = T_o_i.
  T_w_O_ = baseline_detail::levelAnchor(T_o_i_);
}

void WheelOdometry::feed(const Measurement& m) {
  const auto* s = std::get_if<WheelSample>(&m);
  if (!s) return;
  if (started_) integrate(*s);
  started_ = true;
  last_ = *s;
  const Pose T_O_o(baseline_detail::yawRotation(theta_), Eigen::Vector3d(x_, y_, 0.0));
  baseline_detail::appendPose(traj_, s->t_ns, T_w_O_ * T_O_o * T_o_i_);
}

void WheelOdometry::integrate(const WheelSample& s) {
  const double dt = toSec(s.t_ns - last_.t_ns);
  if (dt <= 0) return;
  const double v = opt_.sample_is_interval_mean ? s.v_mps : 0.5 * (s.v_mps + last_.v_mps);
  const double w = opt_.sample_is_interval_mean ? s.omega_radps
                                                : 0.5 * (s.omega_radps + last_.omega_radps);
  const double heading_mid = theta_ + 0.5 * w * dt;  // mid-point rule
  x_ += v * dt * std::cos(heading_mid);
  y_ += v * dt * std::sin(heading_mid);
  theta_ += w * dt;
}

}  // namespace gf
