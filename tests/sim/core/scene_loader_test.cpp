// World assembly: world + robot compile together; load errors name the file.
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "sim/robot/diff_drive.hpp"
#include "sim/world/scene_loader.hpp"
#include "tests/sim/core/sim_test_util.hpp"

namespace gf::sim {
namespace {

using test::assetPath;

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string loadError(const std::string& world, const std::string& robot) {
  try {
    loadScene(world, robot);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(SceneLoader, CompilesFlatWorldWithRobot) {
  ModelPtr m = loadScene(assetPath("worlds/flat.xml"), assetPath("robot/robot.xml"));
  ASSERT_TRUE(m);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, "floor"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "base"), 0);
  EXPECT_LE(m->opt.timestep, 0.002);
  EXPECT_EQ(m->opt.integrator, mjINT_IMPLICIT);
  DiffDriveRobot robot(m.get());
  EXPECT_NEAR(robot.wheelRadius(), 0.0825, 1e-12);
  EXPECT_NEAR(robot.track(), 0.38, 1e-12);
  // Total mass in the Scout-mini / Pioneer class.
  double mass = 0;
  for (int b = 1; b < m->nbody; ++b) mass += m->body_mass[b];
  EXPECT_GT(mass, 15.0);
  EXPECT_LT(mass, 25.0);
}

TEST(SceneLoader, BrokenWorldNamesTheFile) {
  const std::string bad = writeFile("gf_broken_world.xml", "<mujoco><worldbody><geom type=");
  const std::string err = loadError(bad, assetPath("robot/robot.xml"));
  EXPECT_NE(err.find("gf_broken_world.xml"), std::string::npos) << err;
}

TEST(SceneLoader, InvalidElementCarriesMujocoText) {
  const std::string bad = writeFile(
      "gf_bad_element_world.xml", "<mujoco><worldbody><nosuchthing/></worldbody></mujoco>");
  const std::string err = loadError(bad, assetPath("robot/robot.xml"));
  EXPECT_NE(err.find("gf_bad_element_world.xml"), std::string::npos) << err;
  EXPECT_NE(err.find("nosuchthing"), std::string::npos) << err;
}

TEST(SceneLoader, MissingRobotNamesTheFile) {
  const std::string err = loadError(assetPath("worlds/flat.xml"), "/nonexistent/robot_x.xml");
  EXPECT_NE(err.find("/nonexistent/robot_x.xml"), std::string::npos) << err;
}

TEST(SceneLoader, SimulatorRethrowsBrokenWorld) {
  SimConfig c = test::flatConfig(1.0);
  c.world_path = writeFile("gf_broken_world2.xml", "not xml at all <");
  try {
    Simulator sim(c);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gf_broken_world2.xml"), std::string::npos) << e.what();
  }
}

TEST(SceneLoader, RejectsExplicitIntegrator) {
  const std::string robot = writeFile(
      "gf_euler_robot.xml",
      "<mujoco><option integrator=\"Euler\"/><worldbody><body name=\"b\"><freejoint/>"
      "<geom type=\"sphere\" size=\"0.1\"/></body></worldbody></mujoco>");
  const std::string err = loadError(assetPath("worlds/flat.xml"), robot);
  EXPECT_NE(err.find("implicit"), std::string::npos) << err;
}

}  // namespace
}  // namespace gf::sim
