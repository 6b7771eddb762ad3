// Planar wheel (+ gyro) dead reckoning, see dead_reckoning.hpp.
#include "estimator/backend/dead_reckoning.hpp"

#include <cmath>

namespace gf {

void DeadReckoning::start(TimeNs t0, const Pose& T_w_i, WheelSample held) {
  T_w_i0_ = T_w_i;
  t_ns_ = t0;
  v_prev_ = held.v_mps;
  w_prev_ = held.omega_radps;
  p_o_.setZero();
  yaw_ = 0;
  active_ = true;
}

void DeadReckoning::push(const WheelSample& s, double yaw_rate) {
  if (!active_ || s.t_ns <= t_ns_) return;
  const double dt = toSec(s.t_ns - t_ns_);
  // Mid-point rule: half the yaw step, move at the mean speed, the other half.
  const double w = 0.5 * (w_prev_ + yaw_rate), v = 0.5 * (v_prev_ + s.v_mps);
  const double yaw_mid = yaw_ + 0.5 * w * dt;
  p_o_ += Eigen::Vector3d(std::cos(yaw_mid), std::sin(yaw_mid), 0.0) * (v * dt);
  yaw_ += w * dt;
  v_prev_ = s.v_mps;
  w_prev_ = yaw_rate;
  t_ns_ = s.t_ns;
}

Pose DeadReckoning::T_w_i() const {
  const Pose T_o0_o(Eigen::Quaterniond(Eigen::AngleAxisd(yaw_, Eigen::Vector3d::UnitZ())), p_o_);
  return T_w_i0_ * T_i_o_ * T_o0_o * T_i_o_.inverse();
}

bool wheelYawRateFromImu(const std::deque<ImuSample>& imu, TimeNs t_ns, TimeNs max_age_ns,
                         const Eigen::Vector3d& bg, const Eigen::Quaterniond& q_i_o, double* yaw_rate) {
  if (imu.empty() || imu.back().t_ns < t_ns - max_age_ns) return false;
  Eigen::Vector3d g = imu.back().gyro;
  for (std::size_t k = imu.size(); k-- > 1;) {
    if (imu[k - 1].t_ns > t_ns) continue;
    const ImuSample& a = imu[k - 1];
    const ImuSample& b = imu[k];
    if (t_ns - a.t_ns > max_age_ns) return false;  // a gap around t_ns
    const double den = static_cast<double>(b.t_ns - a.t_ns);
    const double u = den > 0 && b.t_ns > t_ns ? static_cast<double>(t_ns - a.t_ns) / den : 1.0;
    g = (1 - u) * a.gyro + u * b.gyro;
    break;
  }
  *yaw_rate = (q_i_o.conjugate() * (g - bg)).z();
  return true;
}

}  // namespace gf
