// judgeRun (scenarios/run/validity.hpp): what makes a run invalid and what the message says.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "estimator/io/strict_yaml.hpp"
#include "scenarios/run/validity.hpp"

namespace gf {
namespace {

sim::SimConfig carpetConfig() {
  sim::SimConfig c;
  c.faults.push_back({"carpet_pull", 8.0, 21.0, {{"x", 1.5}, {"y", 0.0}, {"dir_deg", 60}}});
  return c;
}

sim::FaultEffect idleCarpet() {
  sim::FaultEffect e;
  e.fault_index = 0;
  e.type = "carpet_pull";
  e.start_s = 8;
  e.end_s = 21;
  e.samples = 1300;
  e.robot_xy_start = Eigen::Vector2d(4.0, 0.0);
  return e;
}

TEST(Validity, ACleanAuditIsValid) {
  sim::PhysicsAudit a;
  sim::FaultEffect e = idleCarpet();
  e.symptom_samples = 900;
  e.body_speed_mean = 0.14;
  a.effects.push_back(e);
  const RunValidity v = judgeRun(a, carpetConfig());
  EXPECT_TRUE(v.measured);
  EXPECT_TRUE(v.valid());
  ASSERT_EQ(v.effects.size(), 1u);
  EXPECT_NE(v.effects[0].find("900 of 1300"), std::string::npos) << v.effects[0];
}

TEST(Validity, AFaultWithoutEffectNamesTheCarpetAndTheRobot) {
  sim::PhysicsAudit a;
  a.effects.push_back(idleCarpet());
  const RunValidity v = judgeRun(a, carpetConfig());
  ASSERT_EQ(v.problems.size(), 1u);
  const std::string& p = v.problems[0];
  EXPECT_NE(p.find("fault 0 (carpet_pull, 8-21 s) had no physical effect: body 0.000 m/s, wheels 0.000 m/s"),
            std::string::npos) << p;
  EXPECT_NE(p.find("the robot is not on the carpet: carpet at (1.50, 0.00)"), std::string::npos) << p;
  EXPECT_NE(p.find("robot at (4.00, 0.00) at 8 s"), std::string::npos) << p;
}

TEST(Validity, ContactAndStuckSayWhereAndWhen) {
  sim::PhysicsAudit a;
  sim::UnplannedContact c;
  c.robot_geom = "chassis";
  c.other_geom = "desk_n1_top";
  c.start_s = 12.5;
  c.end_s = 52;
  c.p_w = Eigen::Vector3d(-3.3, 4.2, 0.15);
  c.robot_xy = Eigen::Vector2d(-3.5, 4.0);
  a.contacts.push_back(c);
  a.stuck.push_back({12.6, 52.0, 0.3, Eigen::Vector2d(-3.5, 4.0)});
  const RunValidity v = judgeRun(a, sim::SimConfig{});
  ASSERT_EQ(v.problems.size(), 2u);
  EXPECT_NE(v.problems[0].find("'chassis' touched 'desk_n1_top' from 12.50 s"), std::string::npos) << v.problems[0];
  EXPECT_NE(v.problems[1].find("stuck: commanded 0.30 m/s"), std::string::npos) << v.problems[1];
  EXPECT_NE(v.problems[1].find("robot at (-3.50, 4.00)"), std::string::npos) << v.problems[1];
}

TEST(Validity, JsonRoundTripAndBadFiles) {
  sim::PhysicsAudit a;
  a.effects.push_back(idleCarpet());
  const RunValidity v = judgeRun(a, carpetConfig());
  const std::string dir = testing::TempDir() + "/validity_test";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/validity.json";
  std::ofstream(path) << toJson(v).dump(2);
  const RunValidity back = readValidity(path);
  EXPECT_EQ(back.measured, v.measured);
  EXPECT_EQ(back.problems, v.problems);
  EXPECT_EQ(back.effects, v.effects);
  EXPECT_FALSE(back.valid());
  std::ofstream(path) << R"({"measured": true, "problems": "none", "fault_effects": []})";
  try {
    readValidity(path);
    FAIL() << "a string for 'problems' was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'problems': expected an array"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(readValidity(dir + "/missing.json"), InputError);
}

TEST(Validity, NotMeasuredIsNeitherValidNorInvalid) {
  const nlohmann::json j = toJson(RunValidity{});
  EXPECT_FALSE(j["measured"].get<bool>());
  EXPECT_TRUE(j["valid"].is_null());
}

}  // namespace
}  // namespace gf
