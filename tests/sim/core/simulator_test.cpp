// Simulator (real MuJoCo, camera off): wheel odometry vs truth, route following, stream
// order and determinism, calibration, fault hook.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tests/sim/core/sim_test_util.hpp"

namespace gf::sim {
namespace {

using test::flatConfig;
using test::runAll;

double truthSpeedAt(const std::vector<TruthSample>& truth, TimeNs t) {
  for (const TruthSample& s : truth) if (s.t_ns == t) return s.v_w.head<2>().norm();
  return -1;
}

TEST(Simulator, WheelSpeedMatchesTruthDrivingStraight) {
  SimConfig c = flatConfig(8.0);
  c.wheel.radius_error = 0;
  c.route.commands = {{0.5, 8.0, 0.5, 0.0}};
  Simulator sim(c);
  const auto s = runAll(sim);
  ASSERT_EQ(s.wheel.size(), 200u);  // 25 Hz, k = 1 .. 200
  double wheel = 0, truth = 0;
  int n = 0;
  for (const WheelSample& w : s.wheel) {
    if (toSec(w.t_ns) < 2.0) continue;  // after the ramp
    const double vt = truthSpeedAt(sim.truth(), w.t_ns);
    ASSERT_GT(vt, 0.4);
    EXPECT_NEAR(w.v_mps, vt, 0.02 * vt + 0.004) << "t=" << toSec(w.t_ns);  // 0.004: one tick
    EXPECT_NEAR(w.omega_radps, 0.0, 0.05);
    wheel += w.v_mps;
    truth += vt;
    ++n;
  }
  EXPECT_NEAR(wheel / n, truth / n, 0.02 * truth / n);
  EXPECT_NEAR(truth / n, 0.5, 0.01);
}

TEST(Simulator, RadiusErrorScalesWheelSpeed) {
  SimConfig c = flatConfig(6.0);
  c.wheel.radius_error = 0.05;
  c.route.commands = {{0.5, 6.0, 0.5, 0.0}};
  Simulator sim(c);
  const auto s = runAll(sim);
  double ratio = 0;
  int n = 0;
  for (const WheelSample& w : s.wheel) {
    if (toSec(w.t_ns) < 2.0) continue;
    ratio += w.v_mps / truthSpeedAt(sim.truth(), w.t_ns);
    ++n;
  }
  EXPECT_NEAR(ratio / n, 1.05, 0.01);
}

TEST(Simulator, FollowsSquareRoute) {
  SimConfig c = flatConfig(40.0);
  c.start = {1.0, -0.5, 90.0};
  const double x0 = 1.0, y0 = -0.5, L = 3.0;
  c.route.waypoints = {{x0, y0 + L, 0.5, 0}, {x0 - L, y0 + L, 0.5, 0},
                       {x0 - L, y0, 0.5, 0}, {x0, y0, 0.5, 1.0}};
  Simulator sim(c);
  runAll(sim);
  double max_off = 0;
  for (const TruthSample& t : sim.truth()) {
    const double dx = std::min(std::abs(t.T_w_b.p.x() - x0), std::abs(t.T_w_b.p.x() - (x0 - L)));
    const double dy = std::min(std::abs(t.T_w_b.p.y() - y0), std::abs(t.T_w_b.p.y() - (y0 + L)));
    max_off = std::max(max_off, std::min(dx, dy));
  }
  EXPECT_LT(max_off, 0.3);
  const Pose& end = sim.truth().back().T_w_b;
  EXPECT_LT(std::hypot(end.p.x() - x0, end.p.y() - y0), 0.3);  // back at the start
  EXPECT_NEAR(end.p.z(), 0.0825, 0.005);                        // still on its wheels
}

TEST(Simulator, SameSeedSameStreamAndTimeOrder) {
  SimConfig c = flatConfig(3.0, 99);
  c.route.commands = {{0.2, 3.0, 0.4, 0.5}};
  c.wheel.v_noise_std = 0.01;
  Simulator a(c), b(c);
  const auto sa = runAll(a), sb = runAll(b);
  ASSERT_EQ(sa.all.size(), sb.all.size());
  ASSERT_EQ(sa.imu.size(), 601u);
  ASSERT_EQ(sa.wheel.size(), 75u);
  for (std::size_t i = 0; i < sa.imu.size(); ++i) {
    EXPECT_EQ(sa.imu[i].t_ns, toNs(i / 200.0));
    EXPECT_EQ(sa.imu[i].acc, sb.imu[i].acc);
    EXPECT_EQ(sa.imu[i].gyro, sb.imu[i].gyro);
  }
  for (std::size_t i = 0; i < sa.wheel.size(); ++i) {
    EXPECT_EQ(sa.wheel[i].ticks_left, sb.wheel[i].ticks_left);
    EXPECT_EQ(sa.wheel[i].v_mps, sb.wheel[i].v_mps);
  }
  for (std::size_t i = 1; i < sa.all.size(); ++i) {
    EXPECT_LE(timeOf(sa.all[i - 1]), timeOf(sa.all[i]));
  }
  c.seed = 100;
  Simulator other(c);
  const auto so = runAll(other);
  EXPECT_NE(so.imu[10].acc, sa.imu[10].acc);
}

TEST(Simulator, NextStopsAtDuration) {
  Simulator sim(flatConfig(0.5));
  std::vector<Measurement> out;
  int calls = 0;
  while (sim.next(out)) ++calls;
  EXPECT_GT(calls, 50);
  EXPECT_FALSE(sim.next(out));
  EXPECT_NEAR(sim.time(), 0.5, 1e-9);
  EXPECT_EQ(sim.truth().back().t_ns, toNs(0.5));
  EXPECT_LE(timeOf(out.back()), toNs(0.5));
}

TEST(Simulator, CalibrationFromModel) {
  SimConfig c = flatConfig(0.1);
  Simulator sim(c);
  const Calibration& k = sim.calibration();
  EXPECT_TRUE(k.T_b_i.p.isApprox(Eigen::Vector3d(-0.05, 0.02, 0.12), 1e-9));
  EXPECT_TRUE(k.T_b_i.q.isApprox(Eigen::Quaterniond::Identity(), 1e-9));
  // Camera optical axis (z_c) along body x, image x (x_c) along body -y, y_c along -z.
  const Pose T_b_c = k.T_b_i * k.T_i_c;
  EXPECT_TRUE((T_b_c.R() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX(), 1e-9));
  EXPECT_TRUE((T_b_c.R() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitY(), 1e-9));
  EXPECT_TRUE(T_b_c.p.isApprox(Eigen::Vector3d(0.17, 0, 0.22), 1e-9));
  EXPECT_TRUE((k.T_b_i * k.T_i_o).p.isZero(1e-9));
  EXPECT_NEAR(k.cam.fy, 240.0 / std::tan(21.5 * M_PI / 180.0), 1e-6);
  EXPECT_EQ(k.acc_n, c.imu.acc_n);
  EXPECT_EQ(k.imu_rate_hz, c.imu.rate_hz);
  EXPECT_NEAR(k.gravity, 9.81, 1e-9);
}

TEST(Simulator, UnknownFaultTypeIsRejectedAndTimelineListsInjectedFaults) {
  SimConfig c = flatConfig(1.0);
  c.faults.push_back({"no_such_fault", 0.2, 0.5, {}});
  EXPECT_THROW(Simulator{c}, std::runtime_error);
  Simulator ok(flatConfig(0.1));
  EXPECT_TRUE(ok.faultTimeline().empty());
  SimConfig d = flatConfig(1.0);
  d.faults.push_back({"wheel_slip", 0.2, 0.6, {}});
  Simulator with(d);
  ASSERT_EQ(with.faultTimeline().size(), 1u);
  EXPECT_EQ(with.faultTimeline()[0].type, "wheel_slip");
  EXPECT_DOUBLE_EQ(with.faultTimeline()[0].end_s, 0.6);
}

}  // namespace
}  // namespace gf::sim
