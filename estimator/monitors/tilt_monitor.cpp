#include "estimator/monitors/tilt_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace gf {

TiltMonitor::TiltMonitor(const Eigen::Vector3d& up_i, TiltOptions opt)
    : up_i_(up_i.normalized()), opt_(opt) {}

int TiltMonitor::push(const ImuSample& s) {
  if (opt_.max_deg <= 0 || !s.acc.allFinite()) return 0;
  // Only quasi-static samples tell where up is: impacts, the tumble itself and free fall
  // (|f| far from g) would drag the low-pass for a second after them.
  if (std::abs(s.acc.norm() - opt_.gravity) > opt_.static_band * opt_.gravity) return 0;
  if (last_ns_ < 0) {
    acc_lp_ = s.acc;
  } else {
    const double dt = std::max(0.0, toSec(s.t_ns - last_ns_));
    const double a = opt_.tau_s > 0 ? std::min(1.0, dt / opt_.tau_s) : 1.0;
    acc_lp_ += a * (s.acc - acc_lp_);
  }
  last_ns_ = s.t_ns;
  const double n = acc_lp_.norm();
  if (n < 1e-6) return 0;
  tilt_deg_ = std::acos(std::clamp(acc_lp_.dot(up_i_) / n, -1.0, 1.0)) * 180.0 / M_PI;
  const bool vote = tipped_ ? tilt_deg_ < opt_.max_deg - opt_.hysteresis_deg : tilt_deg_ > opt_.max_deg;
  if (!vote) {
    since_ns_ = -1;
    return 0;
  }
  if (since_ns_ < 0) since_ns_ = s.t_ns;
  if (toSec(s.t_ns - since_ns_) < opt_.hold_s) return 0;
  tipped_ = !tipped_;
  since_ns_ = -1;
  return tipped_ ? 1 : -1;
}

}  // namespace gf
