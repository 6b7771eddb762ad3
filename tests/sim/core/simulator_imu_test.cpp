// Simulator (real MuJoCo, camera off): IMU statistics at rest and consistency with truth.
#include <cmath>

#include <gtest/gtest.h>

#include "sim/sensors/imu_model.hpp"
#include "tests/sim/core/sim_test_util.hpp"

namespace gf::sim {
namespace {

using test::flatConfig;
using test::runAll;

Eigen::Vector3d meanAcc(const std::vector<ImuSample>& v) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (const ImuSample& x : v) m += x.acc;
  return m / static_cast<double>(v.size());
}

TEST(SimulatorImu, StationaryNoiseMatchesConfig) {
  SimConfig c = flatConfig(20.0);
  c.imu.acc_w = c.imu.gyr_w = 0;  // isolate the white noise
  Simulator sim(c);
  const auto s = runAll(sim);
  ASSERT_EQ(s.imu.size(), 4001u);  // 200 Hz, t = 0 .. 20 s inclusive
  const double acc_std = c.imu.acc_n * std::sqrt(c.imu.rate_hz);
  const double gyr_std = c.imu.gyr_n * std::sqrt(c.imu.rate_hz);
  Eigen::Vector3d ma = meanAcc(s.imu), mg = Eigen::Vector3d::Zero();
  for (const ImuSample& x : s.imu) mg += x.gyro / static_cast<double>(s.imu.size());
  Eigen::Vector3d va = Eigen::Vector3d::Zero(), vg = Eigen::Vector3d::Zero();
  for (const ImuSample& x : s.imu) {
    va += (x.acc - ma).cwiseAbs2();
    vg += (x.gyro - mg).cwiseAbs2();
  }
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(std::sqrt(va[a] / s.imu.size()), acc_std, 0.1 * acc_std) << "axis " << a;
    EXPECT_NEAR(std::sqrt(vg[a] / s.imu.size()), gyr_std, 0.1 * gyr_std) << "axis " << a;
  }
}

TEST(SimulatorImu, GravityMagnitudeAtRestAfterRemovingDrawnBias) {
  SimConfig c = flatConfig(5.0, 21);
  Simulator sim(c);
  const auto s = runAll(sim);
  // The same config + seed draws the same initial bias.
  const ImuModel ref(c.imu, 0.001, c.seed);
  const Eigen::Vector3d f = meanAcc(s.imu) - ref.initialAccBias();
  EXPECT_NEAR(f.norm(), 9.81, 0.05);
  EXPECT_GT(f.z(), 9.7);  // IMU z axis up
  EXPECT_GT(ref.initialAccBias().norm(), 1e-3);  // a bias really was drawn
}

TEST(SimulatorImu, NoiseFreeFloorIsRideVibrationNotChatter) {
  // True (noise-free) accelerometer at rest and driving straight at 0.5 m/s. The contact
  // model itself is smooth (no chatter); driving shows only the ride-vibration model's
  // band-limited, speed-proportional vibration: (0.05, 0.05, 0.1) m/s^2 at 0.5 m/s per axis,
  // somewhat reduced by the IMU's 50 Hz low-pass. No spikes: every sample within 6 std.
  SimConfig c = flatConfig(8.0);
  test::noiseFree(c);
  c.route.commands = {{1.0, 8.0, 0.5, 0.0}};
  Simulator sim(c);
  const auto s = runAll(sim);
  auto statsIn = [&](double t0, double t1, Eigen::Vector3d& sd, double& max_dev) {
    std::vector<ImuSample> w;
    for (const ImuSample& x : s.imu) if (toSec(x.t_ns) >= t0 && toSec(x.t_ns) < t1) w.push_back(x);
    const Eigen::Vector3d m = meanAcc(w);
    sd.setZero();
    max_dev = 0;
    for (const ImuSample& x : w) {
      sd += (x.acc - m).cwiseAbs2() / static_cast<double>(w.size());
      max_dev = std::max(max_dev, (x.acc - m).cwiseAbs().maxCoeff());
    }
    sd = sd.cwiseSqrt();
  };
  Eigen::Vector3d sd;
  double max_dev = 0;
  statsIn(0.0, 1.0, sd, max_dev);
  EXPECT_LT(max_dev, 1e-6);  // at rest: exactly still
  statsIn(3.0, 8.0, sd, max_dev);
  EXPECT_GT(sd.z(), 0.06);
  EXPECT_LT(sd.z(), 0.11);
  EXPECT_GT(sd.x(), 0.03);
  EXPECT_LT(sd.x(), 0.06);
  EXPECT_LT(max_dev, 6 * sd.maxCoeff());
}

TEST(SimulatorImu, IntegratedImuReproducesTruthVelocity) {
  // Noise-free IMU, rotated with the true orientation, integrated over a drive with a turn:
  // matches the ground-truth velocity of the IMU point (timestamps / semantics consistent).
  SimConfig c = flatConfig(6.0);
  test::noiseFree(c);
  c.imu.lowpass_hz = 0;
  c.imu.rate_hz = 1000;
  c.route.commands = {{0.5, 6.0, 0.4, 0.3}};
  Simulator sim(c);
  const auto s = runAll(sim);
  const auto& truth = sim.truth();
  const Pose T_b_i = sim.calibration().T_b_i;
  ASSERT_EQ(truth.size(), s.imu.size());  // both at 1 kHz, t = 0 .. duration
  auto v_imu = [&](const TruthSample& t) {
    return Eigen::Vector3d(t.v_w + t.T_w_b.q * t.omega_b.cross(T_b_i.p));
  };
  Eigen::Vector3d v = v_imu(truth[0]);
  const Eigen::Vector3d g(0, 0, -9.81);
  for (std::size_t k = 0; k + 1 < s.imu.size(); ++k) {  // a_k takes v from t_k to t_k+1
    const Eigen::Quaterniond q_w_i = truth[k].T_w_b.q * T_b_i.q;
    v += (q_w_i * s.imu[k].acc + g) * 1e-3;
  }
  const Eigen::Vector3d v_true = v_imu(truth.back());
  EXPECT_GT(v_true.norm(), 0.3);
  EXPECT_LT((v - v_true).norm(), 0.01) << v.transpose() << " vs " << v_true.transpose();
}

}  // namespace
}  // namespace gf::sim
