// Worlds darkroom, corridor, carpet_loop, slope, rough: each loads < 2 s and simulates 10 s with
// the camera without MuJoCo warnings; and each shows what it is for: the ramp is climbed at its
// angle, the rough road shakes the robot, the carpet loop slips under hard acceleration, the
// corridor is long and textured.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "sim/render/renderer.hpp"
#include "sim/robot/diff_drive.hpp"
#include "sim/simulator.hpp"
#include "sim/world/scene_loader.hpp"
#include "tests/sim/core/sim_test_util.hpp"
#include "tests/sim/core/world_smoke.hpp"

namespace gf::sim {
namespace {

SimConfig worldConfig(const std::string& world, double duration_s) {
  SimConfig c;
  c.world_path = test::assetPath("worlds/" + world);
  c.robot_path = test::assetPath("robot/robot.xml");
  c.duration_s = duration_s;
  c.camera.width = 160;
  c.camera.height = 120;
  return c;
}


// Every world of the catalogue loads < 2 s and drives the 10 s smoke route without a MuJoCo
// warning (the simulator throws on one): 151 frames, ~3 m along +x.
class WorldSmokeTest : public ::testing::TestWithParam<std::string> {};

TEST_P(WorldSmokeTest, LoadsAndSimulates) {
  const test::WorldSmoke r = test::runWorldSmoke(GetParam());
  EXPECT_EQ(r.error, "");
  EXPECT_LT(r.load_s, 2.0);
  EXPECT_EQ(r.frames, 151);
  EXPECT_GT(r.final_x_m, 2.0);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, WorldSmokeTest,
                         ::testing::Values("darkroom.xml", "corridor.xml", "carpet_loop.xml",
                                           "slope.xml", "rough.xml", "wall.xml", "hall.xml"),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           return i.param.substr(0, i.param.find('.'));
                         });

// Pitch of the body (rad, nose up positive) from its x axis.
double pitchOf(const Pose& T) {
  const Eigen::Vector3d x = T.q * Eigen::Vector3d::UnitX();
  return std::atan2(x.z(), x.head<2>().norm());
}

TEST(NewWorlds, SlopeIsClimbedAndDescendedAtTwelveDegrees) {
  SimConfig c = worldConfig("slope.xml", 45);
  c.camera.enabled = false;
  c.route.waypoints = {{22.0, 0.0, 0.6, 0.0}};
  Simulator sim(c);
  test::runAll(sim);
  double z_max = 0, pitch_max = 0, pitch_min = 0;
  for (const TruthSample& s : sim.truth()) {
    z_max = std::max(z_max, s.T_w_b.p.z());
    pitch_max = std::max(pitch_max, pitchOf(s.T_w_b));
    pitch_min = std::min(pitch_min, pitchOf(s.T_w_b));
  }
  const Pose& end = sim.truth().back().T_w_b;
  std::printf("slope: z max %.3f m, pitch %.1f .. %.1f deg, end x %.2f z %.3f\n", z_max,
              pitch_min * 180 / M_PI, pitch_max * 180 / M_PI, end.p.x(), end.p.z());
  EXPECT_GT(z_max, 1.0);
  EXPECT_NEAR(pitch_max * 180 / M_PI, 12.0, 1.5);
  EXPECT_NEAR(pitch_min * 180 / M_PI, -12.0, 1.5);
  EXPECT_GT(end.p.x(), 20.0);
  EXPECT_LT(end.p.z(), 0.1);
}

// Std of the true roll/pitch rate (rad/s) while driving 0.5 m/s along x for 8 s.
double tiltRateStd(const std::string& world) {
  SimConfig c = worldConfig(world, 10);
  c.camera.enabled = false;
  c.route.commands = {{0.5, 10.0, 0.5, 0.0}};
  Simulator sim(c);
  test::runAll(sim);
  double s2 = 0;
  int n = 0;
  for (const TruthSample& s : sim.truth()) {
    if (toSec(s.t_ns) < 2.0) continue;
    s2 += s.omega_b.head<2>().squaredNorm();
    ++n;
  }
  return std::sqrt(s2 / std::max(n, 1));
}

TEST(NewWorlds, RoughRoadShakesTheRobot) {
  const double rough = tiltRateStd("rough.xml"), flat = tiltRateStd("flat.xml");
  std::printf("roll/pitch rate rms: rough %.4f rad/s, flat %.4f rad/s\n", rough, flat);
  EXPECT_GT(rough, 0.05);
  EXPECT_GT(rough, 10 * flat);
}

// Wheel-reported over true distance while accelerating hard (0 -> 1.2 m/s in 0.4 s) and
// turning fast.
double wheelOverTruth(const std::string& world) {
  SimConfig c = worldConfig(world, 6);
  c.camera.enabled = false;
  test::noiseFree(c);
  c.wheel.radius_error = 0;
  c.route.max_accel = 3.0;
  c.route.commands = {{0.5, 2.5, 1.2, 0.0}, {2.5, 4.5, 0.6, 1.2}};
  Simulator sim(c);
  const auto s = test::runAll(sim);
  double wheel = 0, truth = 0;
  for (const WheelSample& w : s.wheel) wheel += std::abs(w.v_mps) / 25.0;
  const auto& tr = sim.truth();
  for (std::size_t k = 1; k < tr.size(); ++k)
    truth += (tr[k].T_w_b.p - tr[k - 1].T_w_b.p).head<2>().norm();
  return wheel / truth;
}

TEST(NewWorlds, CarpetLoopSlipsUnderHardAcceleration) {
  const double carpet = wheelOverTruth("carpet_loop.xml"), office = wheelOverTruth("office.xml");
  std::printf("wheel / truth distance: carpet loop %.3f, office %.3f\n", carpet, office);
  EXPECT_GT(carpet, 1.05);
  EXPECT_LT(std::abs(office - 1.0), 0.02);
}

TEST(NewWorlds, CorridorIsLongAndTextured) {
  ModelPtr m = loadScene(test::assetPath("worlds/corridor.xml"),
                         test::assetPath("robot/robot.xml"));
  DataPtr d(mj_makeData(m.get()));
  DiffDriveRobot robot(m.get());
  Renderer r(m.get(), 320, 240);
  int min_corners = 1 << 30;
  for (double x : {0.0, 12.0, 24.0, 36.0}) {
    for (double yaw : {0.0, 0.6, -0.6}) {
      mj_resetData(m.get(), d.get());
      robot.place(m.get(), d.get(), x, 0.0, yaw);
      cv::Mat rgb, depth, g;
      r.render(m.get(), d.get(), robot.cameraId(), rgb, depth);
      cv::cvtColor(rgb, g, cv::COLOR_BGR2GRAY);
      std::vector<cv::Point2f> pts;
      cv::goodFeaturesToTrack(g, pts, 300, 0.01, 8);
      min_corners = std::min(min_corners, static_cast<int>(pts.size()));
    }
  }
  const int east = mj_name2id(m.get(), mjOBJ_GEOM, "wall_east");
  ASSERT_GE(east, 0);
  std::printf("corridor: east wall at x = %.1f m, min corners per view %d\n",
              m->geom_pos[3 * east], min_corners);
  EXPECT_GE(m->geom_pos[3 * east], 40.0);
  EXPECT_GE(min_corners, 100);
}

}  // namespace
}  // namespace gf::sim
