#include "estimator/init/wheel_dynamic_init.hpp"

#include <cmath>

namespace gf {
namespace {

// Wheel yaw rate held from the latest wheel sample at or before t (rad/s).
double wheelOmegaAt(const std::vector<WheelSample>& w, TimeNs t) {
  double om = w.front().omega_radps;
  for (const auto& s : w)
    if (s.t_ns <= t) om = s.omega_radps;
  return om;
}

Eigen::Vector3d gyroBias(const std::vector<WheelInitInterval>& iv, const Eigen::Quaterniond& q_i_o) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& k : iv) {
    if (k.wheel.empty()) continue;
    for (const auto& s : k.imu) {
      sum += s.gyro - q_i_o * Eigen::Vector3d(0, 0, wheelOmegaAt(k.wheel, s.t_ns));
      ++n;
    }
  }
  return n > 0 ? Eigen::Vector3d(sum / n) : Eigen::Vector3d::Zero();
}

// T_o(k-1)_o(k) from the wheel with the bias-corrected gyro.
Pose wheelDelta(const WheelInitInterval& k, const Eigen::Vector3d& bg, const Eigen::Quaterniond& q_i_o,
                const WheelPreintegrationOptions& wopt, double* dist) {
  WheelPreintegrationOptions o = wopt;
  o.use_imu_gyro = true;
  WheelPreintegration w(k.wheel.front(), imuGyroInWheel(k.imu, k.wheel.front().t_ns, bg, q_i_o), o);
  for (std::size_t s = 1; s < k.wheel.size(); ++s) {
    if (k.wheel[s].t_ns <= w.lastTimeNs()) continue;
    w.push(k.wheel[s], imuGyroInWheel(k.imu, k.wheel[s].t_ns, bg, q_i_o));
    *dist += std::abs(0.5 * (k.wheel[s].v_mps + k.wheel[s - 1].v_mps)) *
             toSec(k.wheel[s].t_ns - k.wheel[s - 1].t_ns);
  }
  return Pose(w.deltaQ(), w.deltaP());
}

WheelDynamicInitResult failed(WheelDynamicInitResult r, const char* why) {
  r.why = why;
  return r;
}

}  // namespace

WheelDynamicInitResult wheelDynamicInit(const std::vector<WheelInitInterval>& iv, const Pose& T_i_o,
                                        const WheelPreintegrationOptions& wopt,
                                        const WheelDynamicInitOptions& o) {
  WheelDynamicInitResult r;
  if (iv.size() < 2) return failed(r, "too_few_frames");
  for (const auto& k : iv)
    if (k.wheel.size() < 2 || k.imu.size() < 2) return failed(r, "missing_wheel_or_imu");
  const Pose T_o_i = T_i_o.inverse();
  r.bg = gyroBias(iv, T_i_o.q);
  // Poses (in the first wheel frame o0) and velocities of the IMU.
  std::vector<Pose> T(iv.size() + 1);
  std::vector<Eigen::Vector3d> v(iv.size() + 1);
  Pose T_o0_o;  // identity
  auto velocity = [&](const Pose& T_o0_ok, const WheelSample& ws, const ImuSample& is) {
    const Eigen::Vector3d w_o0 = T_o0_ok.q * (T_i_o.q.conjugate() * (is.gyro - r.bg));
    return Eigen::Vector3d(T_o0_ok.q * Eigen::Vector3d(ws.v_mps, 0, 0) + w_o0.cross(T_o0_ok.q * T_o_i.p));
  };
  T[0] = T_o0_o * T_o_i;
  v[0] = velocity(T_o0_o, iv[0].wheel.front(), iv[0].imu.front());
  for (std::size_t k = 0; k < iv.size(); ++k) {
    T_o0_o = T_o0_o * wheelDelta(iv[k], r.bg, T_i_o.q, wopt, &r.distance_m);
    T[k + 1] = T_o0_o * T_o_i;
    v[k + 1] = velocity(T_o0_o, iv[k].wheel.back(), iv[k].imu.back());
  }
  if (r.distance_m < o.min_distance_m) return failed(r, "not_moving");
  // Up direction in o0: mean of (R_o0_i f - a), f the specific force, a the wheel acceleration.
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  int n = 0;
  for (std::size_t k = 0; k < iv.size(); ++k) {
    const double dt = toSec(iv[k].imu.back().t_ns - iv[k].imu.front().t_ns);
    if (dt <= 0) continue;
    const Eigen::Vector3d a = (v[k + 1] - v[k]) / dt;
    for (const auto& s : iv[k].imu) {
      const double u = toSec(s.t_ns - iv[k].imu.front().t_ns) / dt;
      up += T[k].q.slerp(u, T[k + 1].q) * s.acc - a;
      ++n;
    }
  }
  up /= std::max(n, 1);
  r.gravity_norm = up.norm();
  if (std::abs(r.gravity_norm / o.gravity - 1.0) > o.max_gravity_err) return failed(r, "bad_gravity");
  const Eigen::Quaterniond R_align = Eigen::Quaterniond::FromTwoVectors(up.normalized(), Eigen::Vector3d::UnitZ());
  r.tilt_deg = std::acos(std::min(1.0, up.normalized().z())) * 180.0 / M_PI;
  for (std::size_t k = 0; k < T.size(); ++k) {
    r.T_w_i.push_back(Pose(R_align * T[k].q, R_align * T[k].p));
    r.v_w.push_back(R_align * v[k]);
  }
  r.ok = true;
  return r;
}

}  // namespace gf
