#include "estimator/init/stationary_init.hpp"
#include "estimator/types/pose.hpp"

#include <random>

#include <gtest/gtest.h>

namespace gf {
namespace {

std::vector<ImuSample> stillImu(const Eigen::Quaterniond& R_w_i, const Eigen::Vector3d& bg, double acc_sd,
                                double gyr_sd, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> na(0, acc_sd), ng(0, gyr_sd);
  std::vector<ImuSample> out;
  for (int k = 0; k < 200; ++k) {
    ImuSample s;
    s.t_ns = toNs(k * 0.005);
    s.acc = R_w_i.conjugate() * Eigen::Vector3d(0, 0, 9.81) + Eigen::Vector3d(na(rng), na(rng), na(rng));
    s.gyro = bg + Eigen::Vector3d(ng(rng), ng(rng), ng(rng));
    out.push_back(s);
  }
  return out;
}

TEST(StationaryInit, GravityDirectionAndGyroBias) {
  const Eigen::Quaterniond R(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(-0.03, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d bg(0.01, -0.02, 0.005);
  const auto imu = stillImu(R, bg, 0.17, 0.04, 1);
  const StationaryInit si = stationaryInit(imu);
  // Gravity direction in the IMU frame agrees (yaw is free).
  const Eigen::Vector3d z_est = si.R_w_i.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d z_gt = R.conjugate() * Eigen::Vector3d::UnitZ();
  EXPECT_LT(std::acos(std::min(1.0, z_est.dot(z_gt))) * 180 / M_PI, 0.5);
  EXPECT_NEAR(yawOf(si.R_w_i), 0.0, 1e-9);
  EXPECT_LT((si.bg - bg).norm(), 0.01);
  EXPECT_THROW(stationaryInit({}), std::invalid_argument);
}

TEST(StationaryInit, StillnessVoteUsesTheNoiseFloor) {
  const double acc_n = 0.0124, gyr_n = 0.003, rate = 200;  // per-sample sd = n * sqrt(rate)
  auto imu = stillImu(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), acc_n * std::sqrt(rate),
                      gyr_n * std::sqrt(rate), 2);
  StillnessStats s = stillnessStats(imu, {});
  EXPECT_TRUE(imuStill(s, acc_n, gyr_n, rate, 0.05, 0.01, 0.05));
  // Accelerating at 1 m/s^2 half of the time: not still.
  for (std::size_t k = 100; k < imu.size(); ++k) imu[k].acc.x() += 1.0;
  s = stillnessStats(imu, {});
  EXPECT_FALSE(imuStill(s, acc_n, gyr_n, rate, 0.05, 0.01, 0.05));
  WheelSample w;
  w.v_mps = 0.3;
  EXPECT_NEAR(stillnessStats(imu, {w, w}).wheel_speed, 0.3, 1e-12);
}

}  // namespace
}  // namespace gf
