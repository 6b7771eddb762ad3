#include "estimator/init/stationary_init.hpp"

#include <cmath>
#include <stdexcept>

#include "estimator/types/pose.hpp"

namespace gf {

StillnessStats stillnessStats(const std::vector<ImuSample>& imu,
                              const std::vector<WheelSample>& wheel) {
  StillnessStats s;
  s.n_imu = static_cast<int>(imu.size());
  s.n_wheel = static_cast<int>(wheel.size());
  if (!imu.empty()) {
    Eigen::Vector3d ma = Eigen::Vector3d::Zero(), mg = Eigen::Vector3d::Zero();
    for (const auto& m : imu) {
      ma += m.acc;
      mg += m.gyro;
    }
    const double N = static_cast<double>(imu.size());
    ma /= N;
    mg /= N;
    double va = 0, vg = 0;
    for (const auto& m : imu) {
      va += (m.acc - ma).squaredNorm();
      vg += (m.gyro - mg).squaredNorm();
    }
    s.acc_std = std::sqrt(va / N);
    s.gyr_std = std::sqrt(vg / N);
    s.gyr_mean = mg.norm();
    s.duration_s = toSec(imu.back().t_ns - imu.front().t_ns);
  }
  double sum_v = 0;
  for (const auto& w : wheel) sum_v += std::abs(w.v_mps);
  s.wheel_speed = wheel.empty() ? 0.0 : sum_v / static_cast<double>(wheel.size());
  return s;
}

bool imuStill(const StillnessStats& s, double acc_n, double gyr_n, double rate_hz,
              double acc_excess, double gyr_excess, double gyr_max) {
  const double k = std::sqrt(3.0 * rate_hz);
  return s.n_imu >= 10 && s.acc_std < k * acc_n + acc_excess && s.gyr_std < k * gyr_n + gyr_excess &&
         s.gyr_mean < gyr_max;
}

StationaryInit stationaryInit(const std::vector<ImuSample>& imu) {
  if (imu.size() < 10) throw std::invalid_argument("stationaryInit: need >= 10 IMU samples");
  StationaryInit r;
  for (const auto& m : imu) {
    r.acc_mean += m.acc;
    r.bg += m.gyro;
  }
  r.acc_mean /= static_cast<double>(imu.size());
  r.bg /= static_cast<double>(imu.size());
  // Specific force at rest = R_w_i^T * (0, 0, +g): rotate it onto world +z.
  Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(r.acc_mean, Eigen::Vector3d::UnitZ());
  const double yaw = yawOf(q);
  r.R_w_i = (Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()) * q).normalized();
  return r;
}

}  // namespace gf
