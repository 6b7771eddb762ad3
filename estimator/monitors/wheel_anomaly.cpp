#include "estimator/monitors/wheel_anomaly.hpp"

#include <algorithm>

namespace gf {
namespace {

// Translation of the IMU frame implied by the wheel relative pose (dq, dp), in IMU frame at i.
Eigen::Vector3d wheelToImu(const Eigen::Quaterniond& dq, const Eigen::Vector3d& dp, const Pose& T_i_o) {
  const Eigen::Matrix3d R_io = T_i_o.q.toRotationMatrix();
  return R_io * dp + T_i_o.p - R_io * dq.toRotationMatrix() * R_io.transpose() * T_i_o.p;
}

}  // namespace

WheelAnomalyCheck checkWheelAnomaly(const Eigen::Quaterniond& q_w_i, const Eigen::Vector3d& v_w,
                                    const Eigen::Vector3d& g_w, const ImuPreintegration& imu,
                                    const WheelPreintegration& wheel, const Pose& T_i_o,
                                    const WheelAnomalyOptions& o) {
  WheelAnomalyCheck c;
  const double dt = imu.sumDt();
  // p_i(i)_i(j) = R_i^T (v dt + g dt^2 / 2) + alpha   (IMU preintegration, position term)
  c.dp_imu = q_w_i.conjugate() * (v_w * dt + 0.5 * g_w * dt * dt) + imu.deltaP();
  // T_i_i' = T_i_o T_o_o' T_o_i: translation R_io dp_o + p_io - R_io dq_o R_io^T p_io.
  c.dp_wheel = wheelToImu(wheel.deltaQ(), wheel.deltaP(), T_i_o);
  c.diff_m = (c.dp_wheel - c.dp_imu).norm();
  const double scale = o.ref_interval_s > 0 ? std::max(1.0, dt / o.ref_interval_s) : 1.0;
  c.threshold_m = o.threshold_m * scale;
  c.anomaly = c.diff_m > c.threshold_m;
  return c;
}

WheelAnomalyHorizonCheck checkWheelAnomalyHorizon(const Eigen::Quaterniond& q_w_i,
                                                  const Eigen::Vector3d& v_w, const Eigen::Vector3d& g_w,
                                                  const std::vector<AnomalyInterval>& iv,
                                                  const Pose& T_i_o, const WheelAnomalyHorizonOptions& o) {
  WheelAnomalyHorizonCheck h;
  Eigen::Quaterniond q = q_w_i;
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = v_w;
  Pose T_o;  // wheel frame at the horizon start -> now
  for (std::size_t k = 0; k < iv.size(); ++k) {
    const ImuPreintegration& imu = *iv[k].imu;
    const double dt = imu.sumDt();
    const Eigen::Vector3d dp_k = v * dt + 0.5 * g_w * dt * dt + q * imu.deltaP();  // world
    if (k + 1 == iv.size()) {  // newest interval, in the IMU frame at its start
      WheelAnomalyCheck& c = h.last;
      c.dp_imu = q.conjugate() * dp_k;
      c.dp_wheel = wheelToImu(iv[k].wheel_delta.q, iv[k].wheel_delta.p, T_i_o);
      c.diff_m = (c.dp_wheel - c.dp_imu).norm();
      c.threshold_m = o.threshold_m * std::max(1.0, dt / o.ref_interval_s);
      c.anomaly = c.diff_m > c.threshold_m;
    }
    p += dp_k;
    v += g_w * dt + q * imu.deltaV();
    q = (q * imu.deltaQ()).normalized();
    T_o = T_o * iv[k].wheel_delta;
    h.horizon_s += dt;
  }
  h.horizon_diff_m = (wheelToImu(T_o.q, T_o.p, T_i_o) - q_w_i.conjugate() * p).norm();
  h.horizon_threshold_m = o.threshold_m + o.excess_mps * std::max(0.0, h.horizon_s - o.ref_interval_s);
  const double last_dt = iv.empty() ? 0.0 : iv.back().imu->sumDt();
  const bool last_moves = h.last.diff_m > o.min_last_m * std::max(1.0, last_dt / o.ref_interval_s);
  h.anomaly = h.last.anomaly || (h.horizon_diff_m > h.horizon_threshold_m && last_moves);
  return h;
}

std::size_t horizonStart(const std::vector<TimeNs>& t, double horizon_s, TimeNs still_since) {
  const std::size_t n = t.size();
  std::size_t a = n - 2;
  while (a >= 1 && toSec(t.back() - t[a]) < horizon_s && toSec(t.back() - t[a - 1]) <= 4 * horizon_s &&
         t[a - 1] >= still_since)
    --a;
  return a;
}

}  // namespace gf
