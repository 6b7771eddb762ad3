// Physics faults on the flat world (camera off): wheel slip, suspension (wheels in the air),
// carpet pulled under a still robot; timeline; validation; no-fault runs unchanged.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sim/simulator.hpp"
#include "tests/sim/core/sim_test_util.hpp"

namespace gf::sim {
namespace {

using test::flatConfig;
using test::runAll;

struct Window {
  double wheel_dist = 0;  // integral of |wheel v| over the window, m
  double truth_dist = 0;  // true horizontal path length over the window, m
  double max_truth_speed = 0, min_wheel_speed = 1e9, max_wheel_speed = 0;  // m/s
};

// Wheel and truth statistics inside [t0, t1).
Window measure(const Simulator& sim, const test::Streams& s, double t0, double t1) {
  Window w;
  const double dt_w = 1.0 / 25.0;
  for (const WheelSample& x : s.wheel) {
    const double t = toSec(x.t_ns);
    if (t < t0 || t >= t1) continue;
    w.wheel_dist += std::abs(x.v_mps) * dt_w;
    w.min_wheel_speed = std::min(w.min_wheel_speed, std::abs(x.v_mps));
    w.max_wheel_speed = std::max(w.max_wheel_speed, std::abs(x.v_mps));
  }
  const auto& tr = sim.truth();
  for (std::size_t k = 1; k < tr.size(); ++k) {
    const double t = toSec(tr[k].t_ns);
    if (t < t0 || t >= t1) continue;
    w.truth_dist += (tr[k].T_w_b.p - tr[k - 1].T_w_b.p).head<2>().norm();
    w.max_truth_speed = std::max(w.max_truth_speed, tr[k].v_w.norm());
  }
  return w;
}

TEST(PhysicsFaults, WheelSlipWheelDistanceExceedsTruth) {
  SimConfig c = flatConfig(4.0);
  c.route.commands = {{1.0, 4.0, 0.8, 0.6}};  // accelerate into a turn on the slippery floor
  c.faults.push_back({"wheel_slip", 1.0, 3.0, {{"friction", 0.03}}});
  Simulator sim(c);
  const auto s = runAll(sim);
  const Window w = measure(sim, s, 1.0, 3.0);
  std::printf("wheel_slip mu=0.03: wheel %.3f m, truth %.3f m\n", w.wheel_dist, w.truth_dist);
  EXPECT_GT(w.wheel_dist, 1.5 * w.truth_dist + 0.1);
  ASSERT_EQ(sim.faultTimeline().size(), 1u);
  EXPECT_EQ(sim.faultTimeline()[0].type, "wheel_slip");
  EXPECT_DOUBLE_EQ(sim.faultTimeline()[0].start_s, 1.0);
  EXPECT_DOUBLE_EQ(sim.faultTimeline()[0].end_s, 3.0);

  // The same run without the fault: wheels and truth agree.
  SimConfig ok = c;
  ok.faults.clear();
  Simulator ref(ok);
  const auto sr = runAll(ref);
  const Window wr = measure(ref, sr, 1.0, 3.0);
  std::printf("no slip: wheel %.3f m, truth %.3f m\n", wr.wheel_dist, wr.truth_dist);
  EXPECT_NEAR(wr.wheel_dist, wr.truth_dist, 0.05 * wr.truth_dist + 0.02);
}

TEST(PhysicsFaults, SuspensionWheelsTurnBodyStill) {
  SimConfig c = flatConfig(4.0);
  c.route.commands = {{0.5, 4.0, 0.5, 0.0}};
  c.faults.push_back({"suspension", 1.5, 3.5, {}});
  Simulator sim(c);
  const auto s = runAll(sim);
  const Window w = measure(sim, s, 2.0, 3.5);
  std::printf("suspension: max truth speed %.4f m/s, wheel speed %.3f..%.3f m/s\n",
              w.max_truth_speed, w.min_wheel_speed, w.max_wheel_speed);
  EXPECT_LT(w.max_truth_speed, 0.01);
  EXPECT_GT(w.min_wheel_speed, 0.3);
  double z_before = 0, z_during = 0;
  for (const TruthSample& x : sim.truth()) {
    if (x.t_ns == toNs(1.4)) z_before = x.T_w_b.p.z();
    if (x.t_ns == toNs(3.0)) z_during = x.T_w_b.p.z();
  }
  std::printf("suspension: base z %.4f -> %.4f m\n", z_before, z_during);
  EXPECT_NEAR(z_during - z_before, 0.03, 0.005);
  // After the release the robot drives on.
  const Window after = measure(sim, s, 3.8, 4.0);
  EXPECT_GT(after.truth_dist, 0.02);
}

TEST(PhysicsFaults, CarpetPullMovesStillRobot) {
  SimConfig c = flatConfig(5.0);
  c.start.yaw_deg = 30;
  c.faults.push_back({"carpet_pull", 1.0, 4.5, {{"speed", 0.3}}});
  Simulator sim(c);
  const auto s = runAll(sim);
  const Window w = measure(sim, s, 1.0, 4.5);
  const auto& tr = sim.truth();
  const Eigen::Vector3d d = tr.back().T_w_b.p - tr.front().T_w_b.p;
  std::printf("carpet_pull: body moved %.3f m (dir %.1f deg), max wheel speed %.4f m/s\n",
              d.head<2>().norm(), std::atan2(d.y(), d.x()) * 180 / M_PI, w.max_wheel_speed);
  EXPECT_GT(d.head<2>().norm(), 0.5);
  EXPECT_NEAR(std::atan2(d.y(), d.x()) * 180 / M_PI, 30.0, 2.0);
  EXPECT_LT(w.max_wheel_speed, 0.02);
}

TEST(PhysicsFaults, RejectsUnknownParameterAndType) {
  SimConfig c = flatConfig(1.0);
  c.faults.push_back({"wheel_slip", 0.2, 0.5, {{"mu", 0.1}}});
  EXPECT_THROW(Simulator{c}, std::runtime_error);
  c.faults = {{"no_such_fault", 0.2, 0.5, {}}};
  EXPECT_THROW(Simulator{c}, std::runtime_error);
  c.faults = {{"wheel_slip", 0.5, 0.5, {}}};
  EXPECT_THROW(Simulator{c}, std::runtime_error);
}

}  // namespace
}  // namespace gf::sim
