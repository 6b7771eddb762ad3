#include "estimator/baselines/gyro_wheel_odometry.hpp"

#include <cmath>
#include <cstdint>

namespace gf {
namespace {

bool isStill(const WheelSample& s, const GyroWheelOptions& o) {
  return std::abs(s.v_mps) < o.still_speed_mps && std::abs(s.omega_radps) < o.still_rate_radps;
}

}  // namespace

GyroWheelOdometry::GyroWheelOdometry(const Calibration& calib, GyroWheelOptions opt)
    : opt_(opt), T_i_o_(calib.T_i_o), T_o_i_(calib.T_i_o.inverse()) {}

void GyroWheelOdometry::feed(const Measurement& m) {
  if (started_) return process(m);
  const auto* w = std::get_if<WheelSample>(&m);
  if (!w && !std::holds_alternative<ImuSample>(m)) return;
  pending_.push_back(m);
  if (w && !isStill(*w, opt_)) moved_ = true;
  const double waited = toSec(timeOf(m) - timeOf(pending_.front()));
  if (moved_ || waited >= opt_.init_window_s) startUp();
}

void GyroWheelOdometry::startUp() {
  // Still IMU samples: those up to the last still wheel sample (none without a still one).
  TimeNs t_still = INT64_MIN;
  for (const auto& m : pending_)
    if (const auto* w = std::get_if<WheelSample>(&m)) {
      if (!isStill(*w, opt_)) break;
      t_still = w->t_ns;
    }
  Eigen::Vector3d sum_w = Eigen::Vector3d::Zero(), sum_f = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& m : pending_)
    if (const auto* s = std::get_if<ImuSample>(&m); s && s->t_ns <= t_still) {
      sum_w += s->gyro;
      sum_f += s->acc;
      ++n;
    }
  bg_ = opt_.gyro_bias;
  if (n >= opt_.min_still_imu) {
    if (opt_.estimate_bias) bg_ = sum_w / n;
    q0_ = baseline_detail::attitudeFromGravity(sum_f / n);
  } else {
    // Level wheel plane at the start: the IMU attitude is its mount attitude, yaw removed.
    q0_ = (baseline_detail::levelAnchor(T_o_i_) * T_o_i_).q;
  }
  started_ = true;
  std::vector<Measurement> replay;
  replay.swap(pending_);
  for (const auto& m : replay) process(m);
}

void GyroWheelOdometry::process(const Measurement& m) {
  if (const auto* s = std::get_if<ImuSample>(&m)) onImu(*s);
  if (const auto* s = std::get_if<WheelSample>(&m)) onWheel(*s);
}

void GyroWheelOdometry::onImu(const ImuSample& s) {
  if (!have_imu_) {
    att_.push_back({s.t_ns, q0_});
  } else {
    const double dt = toSec(s.t_ns - last_imu_.t_ns);
    const Eigen::Vector3d w_mid = 0.5 * (last_imu_.gyro + s.gyro) - bg_;  // mid-point rate
    att_.push_back({s.t_ns, (att_.back().q * expSO3(w_mid * dt)).normalized()});
  }
  last_imu_ = s;
  have_imu_ = true;
}

Eigen::Quaterniond GyroWheelOdometry::attitudeAt(TimeNs t) const {
  if (att_.empty()) return q0_;
  if (t >= att_.back().t_ns) {  // extrapolate with the latest rate
    if (!have_imu_) return att_.back().q;
    const double dt = toSec(t - att_.back().t_ns);
    return (att_.back().q * expSO3((last_imu_.gyro - bg_) * dt)).normalized();
  }
  if (t <= att_.front().t_ns) return att_.front().q;
  std::size_t i = 0;
  while (att_[i + 1].t_ns <= t) ++i;
  const double s = static_cast<double>(t - att_[i].t_ns) /
                   static_cast<double>(att_[i + 1].t_ns - att_[i].t_ns);
  return att_[i].q.slerp(s, att_[i + 1].q);
}

void GyroWheelOdometry::onWheel(const WheelSample& s) {
  const Eigen::Quaterniond q_i_o = T_i_o_.q;
  if (!have_wheel_) {
    // Origin: the IMU is at zero position at the first wheel sample.
    p_w_o_ = -((attitudeAt(s.t_ns) * q_i_o) * T_o_i_.p);
  } else {
    // Integrate the forward speed over the attitude samples inside (t_prev, t].
    const TimeNs t0 = last_wheel_.t_ns;
    TimeNs a = t0;
    std::size_t k = 0;
    while (a < s.t_ns) {
      while (k < att_.size() && att_[k].t_ns <= a) ++k;
      const TimeNs b = (k < att_.size() && att_[k].t_ns < s.t_ns) ? att_[k].t_ns : s.t_ns;
      const TimeNs mid = a + (b - a) / 2;
      const double frac = static_cast<double>(mid - t0) / static_cast<double>(s.t_ns - t0);
      const double v = opt_.sample_is_interval_mean
                           ? s.v_mps
                           : last_wheel_.v_mps + frac * (s.v_mps - last_wheel_.v_mps);
      p_w_o_ += (attitudeAt(mid) * q_i_o) * Eigen::Vector3d(v * toSec(b - a), 0, 0);
      a = b;
    }
  }
  last_wheel_ = s;
  have_wheel_ = true;
  const Pose T_w_o(attitudeAt(s.t_ns) * q_i_o, p_w_o_);
  baseline_detail::appendPose(traj_, s.t_ns, T_w_o * T_o_i_);
  while (att_.size() >= 2 && att_[1].t_ns <= s.t_ns) att_.pop_front();
}

}  // namespace gf
