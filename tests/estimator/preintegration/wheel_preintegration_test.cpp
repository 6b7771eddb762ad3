// Wheel preintegration: straight line, circle, covariance growth, IMU-gyro mode and the gyro
// interpolation.
#include "estimator/preintegration/wheel_preintegration.hpp"

#include <gtest/gtest.h>

#include "estimator/types/pose.hpp"

namespace gf {
namespace {

constexpr TimeNs kDtNs = 40'000'000;  // 25 Hz

WheelSample sample(int k, double v, double w) {
  WheelSample s;
  s.t_ns = k * kDtNs;
  s.v_mps = v;
  s.omega_radps = w;
  return s;
}

TEST(WheelPreintegration, StraightLine) {
  WheelPreintegration pre(sample(0, 1.0, 0.0), WheelPreintegrationOptions{});
  for (int k = 1; k <= 50; ++k) pre.push(sample(k, 1.0, 0.0));
  EXPECT_NEAR(pre.sumDt(), 2.0, 1e-12);
  EXPECT_LT((pre.deltaP() - Eigen::Vector3d(2.0, 0.0, 0.0)).norm(), 1e-12);
  EXPECT_LT(pre.deltaQ().angularDistance(Eigen::Quaterniond::Identity()), 1e-12);
}

TEST(WheelPreintegration, CircleMatchesArc) {
  const double v = 1.0, w = 0.5, T = 2.0;
  WheelPreintegration pre(sample(0, v, w), WheelPreintegrationOptions{});
  for (int k = 1; k <= 50; ++k) pre.push(sample(k, v, w));
  const Eigen::Vector3d arc(v / w * std::sin(w * T), v / w * (1.0 - std::cos(w * T)), 0.0);
  EXPECT_LT((pre.deltaP() - arc).norm(), 2e-4);
  EXPECT_NEAR(yawOf(pre.deltaQ()), w * T, 1e-12);
}

TEST(WheelPreintegration, CovarianceGrowsAndCouplesHeadingIntoLateral) {
  WheelPreintegration pre(sample(0, 1.0, 0.2), WheelPreintegrationOptions{});
  double prev_trace = 0.0, prev_yaw_var = 0.0;
  for (int k = 1; k <= 50; ++k) {
    pre.push(sample(k, 1.0, 0.2));
    const Eigen::Matrix<double, 6, 6>& P = pre.covariance();
    EXPECT_GT(P.trace(), prev_trace);
    EXPECT_GT(P(5, 5), prev_yaw_var);
    prev_trace = P.trace();
    prev_yaw_var = P(5, 5);
    EXPECT_LT((P - P.transpose()).norm(), 1e-15);
  }
  const Eigen::Matrix<double, 6, 6>& P = pre.covariance();
  // Yaw: sum of per-step (w_n dt)^2 = 50 * (0.05 * 0.04)^2.
  EXPECT_NEAR(P(5, 5), 50 * std::pow(0.05 * 0.04, 2), 1e-12);
  // Heading uncertainty makes the lateral position variance exceed the pure speed-noise part.
  EXPECT_GT(P(1, 1), 50 * std::pow(0.02 * 0.04, 2) * 1.5);
  EXPECT_GT(P(1, 5), 0.0);  // lateral error correlates with yaw error
  EXPECT_TRUE(pre.sqrtInformation().allFinite());
}

TEST(WheelPreintegration, GyroInterpolationIsLinearAndClamped) {
  std::vector<ImuSample> imu(3);
  for (int k = 0; k < 3; ++k) {
    imu[k].t_ns = k * 5'000'000;
    imu[k].gyro = Eigen::Vector3d(0.1 * k, -0.2 * k, 1.0 + k);
  }
  EXPECT_LT((interpolateGyro(imu, 2'500'000) - Eigen::Vector3d(0.05, -0.1, 1.5)).norm(), 1e-15);
  EXPECT_LT((interpolateGyro(imu, 6'000'000) - Eigen::Vector3d(0.12, -0.24, 2.2)).norm(), 1e-15);
  EXPECT_EQ(interpolateGyro(imu, 5'000'000), imu[1].gyro);
  EXPECT_EQ(interpolateGyro(imu, -1), imu[0].gyro);
  EXPECT_EQ(interpolateGyro(imu, 99'000'000), imu[2].gyro);
  EXPECT_THROW(interpolateGyro({}, 0), std::invalid_argument);
  // Bias removed and rotated into the wheel frame: R_i_o = yaw 90 deg.
  const Eigen::Quaterniond q_i_o(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d bg(0.01, 0.02, 0.03);
  const Eigen::Vector3d w_o = imuGyroInWheel(imu, 5'000'000, bg, q_i_o);
  const Eigen::Vector3d w_i = imu[1].gyro - bg;
  EXPECT_LT((w_o - Eigen::Vector3d(w_i.y(), -w_i.x(), w_i.z())).norm(), 1e-14);
}

TEST(WheelPreintegration, ImuGyroModeUsesGyroNotWheelYawRate) {
  // The IMU (yawed by 90 deg w.r.t. the wheel frame) sees a yaw rate of 0.5 rad/s plus bias;
  // the wheel encoder reports a wrong yaw rate (slip). The gyro mode follows the gyro.
  const Eigen::Quaterniond q_i_o(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d bg(0.002, -0.001, 0.003);
  std::vector<ImuSample> imu;
  for (int k = 0; k <= 400; ++k) {
    ImuSample s;
    s.t_ns = k * 5'000'000;
    s.gyro = Eigen::Vector3d(0.0, 0.0, 0.5) + bg;
    imu.push_back(s);
  }
  WheelPreintegrationOptions opt;
  opt.use_imu_gyro = true;
  EXPECT_THROW(WheelPreintegration(sample(0, 1.0, 0.9), opt), std::logic_error);
  WheelPreintegration pre(sample(0, 1.0, 0.9), imuGyroInWheel(imu, 0, bg, q_i_o), opt);
  EXPECT_THROW(pre.push(sample(1, 1.0, 0.9)), std::logic_error);
  for (int k = 1; k <= 50; ++k) pre.push(sample(k, 1.0, 0.9), imuGyroInWheel(imu, k * kDtNs, bg, q_i_o));
  EXPECT_NEAR(yawOf(pre.deltaQ()), 1.0, 1e-9);
  const Eigen::Vector3d arc(2.0 * std::sin(1.0), 2.0 * (1.0 - std::cos(1.0)), 0.0);
  EXPECT_LT((pre.deltaP() - arc).norm(), 2e-4);
  // Yaw noise from the gyro density (variance gyr_n^2 * T); roll/pitch keep the planar wheel
  // noise (w_rp_n per step), as the gyro replaces only the yaw rate.
  EXPECT_NEAR(pre.covariance()(5, 5) / (opt.gyr_n * opt.gyr_n * 2.0), 1.0, 1e-3);
  const double dt = 2.0 / 50;
  EXPECT_NEAR(pre.covariance()(3, 3) / (opt.w_rp_n * opt.w_rp_n * dt * 2.0), 1.0, 1e-3);
}

}  // namespace
}  // namespace gf
