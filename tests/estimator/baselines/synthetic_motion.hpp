// Noise-free synthetic data for the baseline tests: a differential-drive robot on level ground,
// standing still until t_move_s, then driving at constant forward speed v and yaw rate omega
// (a straight line for omega = 0, a circle otherwise). Truth, IMU readings (angular rate and
// specific force computed analytically, lever arm included) and wheel samples (means over the
// preceding interval, like differenced encoder ticks) are exact.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "estimator/baselines/baseline.hpp"
#include "estimator/io/dataset_format.hpp"

namespace gf::test {

struct Motion {
  double t_move_s = 0.0;  // standing still before this time, s
  double v = 1.0;         // forward speed afterwards, m/s
  double omega = 0.0;     // yaw rate afterwards, rad/s
  double ramp_s = 0.0;    // v and omega ramp up linearly over this time (0: step), s
};

/// Fraction of full speed at tau = t - t_move (0 before the start), and its integral.
inline double speedFraction(const Motion& m, double tau) {
  if (tau <= 0) return 0.0;
  return m.ramp_s > 0 ? std::min(1.0, tau / m.ramp_s) : 1.0;
}
inline double speedFractionIntegral(const Motion& m, double tau) {
  if (tau <= 0) return 0.0;
  if (m.ramp_s <= 0) return tau;
  return tau < m.ramp_s ? 0.5 * tau * tau / m.ramp_s : tau - 0.5 * m.ramp_s;
}

struct StreamOptions {
  double duration_s = 10.0;
  double imu_hz = 200.0;
  double wheel_hz = 25.0;
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();  // added to every gyro reading, rad/s
  double wheel_scale = 1.0;                             // reported speed = scale * true speed
};

/// A calibration with a tilted, rotated IMU mount and a lever arm (exercises the extrinsics).
inline Calibration testCalibration() {
  Calibration c;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
  c.T_i_o = Pose(q, Eigen::Vector3d(-0.1, 0.03, -0.2));
  return c;
}

/// Wheel frame o in the planar frame O (o at t = 0). Ramp part by Simpson quadrature (smooth
/// integrand, error ~1e-12 m), constant-speed part in closed form.
inline Pose wheelPose(const Motion& m, double t) {
  const double tau = std::max(0.0, t - m.t_move_s);
  const auto heading = [&](double x) { return m.omega * speedFractionIntegral(m, x); };
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  const double tr = std::min(tau, m.ramp_s);
  if (tr > 0) {
    const int n = 400;  // even
    const double h = tr / n;
    for (int k = 0; k <= n; ++k) {
      const double x = k * h, w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      p += w * h / 3.0 * m.v * speedFraction(m, x) * Eigen::Vector3d(std::cos(heading(x)), std::sin(heading(x)), 0);
    }
  }
  if (tau > tr) {  // constant v and omega on [tr, tau]
    const double a = heading(tr), b = heading(tau);
    if (std::abs(m.omega) > 1e-12)
      p += m.v / m.omega * Eigen::Vector3d(std::sin(b) - std::sin(a), std::cos(a) - std::cos(b), 0);
    else
      p += m.v * (tau - tr) * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
  }
  return Pose(Eigen::Quaterniond(Eigen::AngleAxisd(heading(tau), Eigen::Vector3d::UnitZ())), p);
}

/// True T_w_i, with w anchored so that the IMU pose at t_anchor has zero position and yaw.
inline Pose imuTruth(const Motion& m, const Calibration& c, double t, double t_anchor) {
  const Pose T_o_i = c.T_i_o.inverse();
  const Pose anchor = baseline_detail::levelAnchor(wheelPose(m, t_anchor) * T_o_i);
  return anchor * wheelPose(m, t) * T_o_i;
}

inline ImuSample imuAt(const Motion& m, const Calibration& c, TimeNs t_ns, const Eigen::Vector3d& bg) {
  const double tau = toSec(t_ns) - m.t_move_s;
  const Pose T_w_o = wheelPose(m, toSec(t_ns));
  const Pose T_o_i = c.T_i_o.inverse();
  const double s = speedFraction(m, tau);
  const double ds = (tau > 0 && m.ramp_s > 0 && tau < m.ramp_s) ? 1.0 / m.ramp_s : 0.0;  // ds/dt
  const Eigen::Vector3d w_o(0, 0, m.omega * s), dw_o(0, 0, m.omega * ds);
  const double th = m.omega * speedFractionIntegral(m, tau);
  const Eigen::Vector3d fwd(std::cos(th), std::sin(th), 0), left(-std::sin(th), std::cos(th), 0);
  // o's acceleration: tangential v' plus centripetal v * omega; then the lever-arm terms.
  const Eigen::Vector3d a_w_o = m.v * ds * fwd + m.v * s * m.omega * s * left;
  const Eigen::Vector3d r = T_o_i.p;
  const Eigen::Vector3d a_w_i = a_w_o + T_w_o.R() * (dw_o.cross(r) + w_o.cross(w_o.cross(r)));
  const Eigen::Matrix3d R_w_i = T_w_o.R() * T_o_i.R();
  ImuSample out;
  out.t_ns = t_ns;
  out.gyro = c.T_i_o.R() * w_o + bg;
  out.acc = R_w_i.transpose() * (a_w_i - Eigen::Vector3d(0, 0, -c.gravity));
  return out;
}

/// Wheel sample at t: mean speed and yaw rate over (t_prev, t] (instantaneous at the first one).
inline WheelSample wheelAt(const Motion& m, TimeNs t_prev, TimeNs t_ns, bool first, double scale) {
  const double t = toSec(t_ns) - m.t_move_s, tp = toSec(t_prev) - m.t_move_s;
  const double frac = first ? speedFraction(m, t)
                            : (speedFractionIntegral(m, t) - speedFractionIntegral(m, tp)) / (t - tp);
  WheelSample s;
  s.t_ns = t_ns;
  s.v_mps = scale * m.v * frac;
  s.omega_radps = m.omega * frac;
  return s;
}

/// The measurement stream in stream order (t, then IMU < wheel < RGB-D < GNSS).
inline std::vector<Measurement> makeStream(const Motion& m, const Calibration& c, const StreamOptions& o) {
  std::vector<Measurement> out;
  const TimeNs end = toNs(o.duration_s);
  const TimeNs di = toNs(1.0 / o.imu_hz), dw = toNs(1.0 / o.wheel_hz);
  for (TimeNs t = 0; t <= end; t += di) out.push_back(imuAt(m, c, t, o.gyro_bias));
  for (TimeNs t = 0; t <= end; t += dw) out.push_back(wheelAt(m, t - dw, t, t == 0, o.wheel_scale));
  std::stable_sort(out.begin(), out.end(), dataset::measurementBefore);
  return out;
}

struct TrajError {
  double max_pos_m = 0;    // largest position error, m
  double max_rot_rad = 0;  // largest rotation error, rad
  double final_pos_m = 0;  // position error at the last pose, m
};

/// Errors of an estimated trajectory against the truth anchored at its first pose.
inline TrajError compare(const std::vector<StampedPose>& est, const Motion& m, const Calibration& c) {
  TrajError e;
  if (est.empty()) return e;
  for (const auto& sp : est) {
    const Pose gt = imuTruth(m, c, sp.t, est.front().t);
    e.final_pos_m = (sp.T.p - gt.p).norm();
    e.max_pos_m = std::max(e.max_pos_m, e.final_pos_m);
    e.max_rot_rad = std::max(e.max_rot_rad, logSO3(gt.q.conjugate() * sp.T.q).norm());
  }
  return e;
}

/// Runs a baseline over a stream.
inline std::vector<StampedPose> run(Baseline& b, const std::vector<Measurement>& stream) {
  for (const auto& m : stream) b.feed(m);
  return b.trajectory();
}

}  // namespace gf::test
