// PhysicsAuditor through the simulator: unplanned contacts, stuck spans and the symptom of each
// physical fault, on the flat and office worlds (camera off).
#include <gtest/gtest.h>

#include "sim/simulator.hpp"
#include "tests/sim/core/sim_test_util.hpp"

namespace gf::sim {
namespace {

using test::assetPath;
using test::flatConfig;
using test::runAll;

PhysicsAudit auditOf(const SimConfig& c) {
  Simulator sim(c);
  runAll(sim);
  return sim.physicsAudit();
}

TEST(PhysicsAudit, PlainDriveIsClean) {
  SimConfig c = flatConfig(6.0);
  c.route.commands = {{0.5, 3.0, 0.5, 0.0}, {3.0, 6.0, 0.0, 0.8}};  // straight, then spot turn
  const PhysicsAudit a = auditOf(c);
  EXPECT_TRUE(a.contacts.empty()) << a.contacts.front().robot_geom << " - " << a.contacts.front().other_geom;
  EXPECT_TRUE(a.stuck.empty());
  EXPECT_TRUE(a.effects.empty());
}

TEST(PhysicsAudit, CarpetUnderTheRobotMovesIt) {
  SimConfig c = flatConfig(5.0);
  c.faults.push_back({"carpet_pull", 1.0, 4.0, {{"speed", 0.2}}});
  const PhysicsAudit a = auditOf(c);
  ASSERT_EQ(a.effects.size(), 1u);
  EXPECT_TRUE(a.effects[0].effective());
  EXPECT_GT(a.effects[0].body_speed_mean, 0.1);
  EXPECT_LT(a.effects[0].wheel_speed_mean, 0.01);
  EXPECT_GT(a.effects[0].symptom_samples, a.effects[0].samples / 2);
}

TEST(PhysicsAudit, CarpetElsewhereHasNoEffect) {
  SimConfig c = flatConfig(5.0);
  c.faults.push_back({"carpet_pull", 1.0, 4.0, {{"speed", 0.2}, {"x", 4.0}, {"y", 0.0}}});
  const PhysicsAudit a = auditOf(c);
  ASSERT_EQ(a.effects.size(), 1u);
  EXPECT_FALSE(a.effects[0].effective());
  EXPECT_EQ(a.effects[0].fault_index, 0u);
  EXPECT_LT(a.effects[0].body_speed_mean, 0.001);
  EXPECT_NEAR(a.effects[0].robot_xy_start.x(), 0.0, 0.01);
}

TEST(PhysicsAudit, SuspensionWithStillWheelsHasNoEffect) {
  SimConfig c = flatConfig(3.0);
  c.faults.push_back({"suspension", 0.5, 2.5, {}});
  EXPECT_FALSE(auditOf(c).effects.at(0).effective());
  c.route.commands = {{1.0, 3.0, 0.4, 0.0}};  // the wheels spin in the air
  EXPECT_TRUE(auditOf(c).effects.at(0).effective());
}

TEST(PhysicsAudit, DriveIntoAWallIsAContactAndStuck) {
  SimConfig c = flatConfig(18.0);
  c.world_path = assetPath("worlds/office.xml");
  c.start = {3.0, 0.0, 0.0};  // east wall's inner face at x = 6.0
  c.route.commands = {{0.5, 18.0, 0.5, 0.0}};
  const PhysicsAudit a = auditOf(c);
  ASSERT_FALSE(a.contacts.empty());
  EXPECT_EQ(a.contacts.front().robot_geom, "chassis");  // the chassis reaches the wall first
  EXPECT_EQ(a.contacts.front().other_geom, "wall_east");
  EXPECT_GT(a.contacts.front().start_s, 4.0);
  EXPECT_GT(a.contacts.front().p_w.x(), 5.8);
  ASSERT_EQ(a.stuck.size(), 1u);
  EXPECT_GT(a.stuck[0].end_s - a.stuck[0].start_s, 5.0);
  EXPECT_NEAR(a.stuck[0].cmd_mps, 0.5, 1e-9);
}

TEST(PhysicsAudit, StuckInsideAFaultWindowIsTheFault) {
  SimConfig c = flatConfig(4.0);
  c.route.commands = {{0.5, 4.0, 0.4, 0.0}};
  c.faults.push_back({"suspension", 0.0, 4.0, {}});  // commanded, not moving: what the fault does
  const PhysicsAudit a = auditOf(c);
  EXPECT_TRUE(a.stuck.empty());
  EXPECT_TRUE(a.contacts.empty());
}

}  // namespace
}  // namespace gf::sim
