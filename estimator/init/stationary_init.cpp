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
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    double sum_n = 0, sum_n2 = 0, sum_g = 0;
    for (const auto& m : imu) {
      mean += m.acc;
      const double n = m.acc.norm();
      sum_n += n;
      sum_n2 += n * n;
      sum_g += m.gyro.norm();
    }
    const double N = static_cast<double>(imu.size());
    mean /= N;
    s.acc_norm_std = std::sqrt(std::max(0.0, sum_n2 / N - (sum_n / N) * (sum_n / N)));
    s.gyr_mean = sum_g / N;
    double ang2 = 0;
    const Eigen::Vector3d mdir = mean.normalized();
    for (const auto& m : imu) ang2 += (m.acc.normalized() - mdir).squaredNorm();
    s.acc_dir_std = std::sqrt(ang2 / N);
    s.duration_s = toSec(imu.back().t_ns - imu.front().t_ns);
  }
  double sum_v = 0;
  for (const auto& w : wheel) sum_v += std::abs(w.v_mps);
  s.wheel_speed = wheel.empty() ? 0.0 : sum_v / static_cast<double>(wheel.size());
  return s;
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
