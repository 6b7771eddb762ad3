#include "estimator/monitors/wheel_anomaly.hpp"

#include <algorithm>

namespace gf {

WheelAnomalyCheck checkWheelAnomaly(const Eigen::Quaterniond& q_w_i, const Eigen::Vector3d& v_w,
                                    const Eigen::Vector3d& g_w, const ImuPreintegration& imu,
                                    const WheelPreintegration& wheel, const Pose& T_i_o,
                                    const WheelAnomalyOptions& o) {
  WheelAnomalyCheck c;
  const double dt = imu.sumDt();
  // p_i(i)_i(j) = R_i^T (v dt + g dt^2 / 2) + alpha   (IMU preintegration, position term)
  c.dp_imu = q_w_i.conjugate() * (v_w * dt + 0.5 * g_w * dt * dt) + imu.deltaP();
  // T_i_i' = T_i_o T_o_o' T_o_i: translation R_io dp_o + p_io - R_io dq_o R_io^T p_io.
  const Eigen::Matrix3d R_io = T_i_o.q.toRotationMatrix();
  const Eigen::Matrix3d dR = wheel.deltaQ().toRotationMatrix();
  c.dp_wheel = R_io * wheel.deltaP() + T_i_o.p - R_io * dR * R_io.transpose() * T_i_o.p;
  c.diff_m = (c.dp_wheel - c.dp_imu).norm();
  const double scale = o.ref_interval_s > 0 ? std::max(1.0, dt / o.ref_interval_s) : 1.0;
  c.threshold_m = o.threshold_m * scale;
  c.anomaly = c.diff_m > c.threshold_m;
  return c;
}

}  // namespace gf
