// Faults push/collision, light_change, imu/wheel/camera dropout, wheel_noise_burst,
// dynamic_objects; the fault timeline's params and truth; per-wheel contact truth and the
// truth labels (sim/dataset/truth_labels.hpp).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "sim/dataset/truth_labels.hpp"
#include "sim/faults/light_faults.hpp"
#include "sim/render/renderer.hpp"
#include "sim/robot/diff_drive.hpp"
#include "sim/simulator.hpp"
#include "sim/world/fault_injector.hpp"
#include "sim/world/scene_loader.hpp"
#include "tests/sim/core/sim_test_util.hpp"

namespace gf::sim {
namespace {

using test::flatConfig;
using test::runAll;

TEST(NewFaults, PushMovesTheStillRobotSidewaysWheelsStill) {
  SimConfig c = flatConfig(3.0);
  test::noiseFree(c);
  c.faults.push_back({"push", 1.0, 1.1, {{"force_n", 300}, {"dir_deg", 90}}});
  Simulator sim(c);
  const auto s = runAll(sim);
  const Eigen::Vector3d d = sim.truth().back().T_w_b.p - sim.truth().front().T_w_b.p;
  double max_wheel = 0;
  for (const WheelSample& w : s.wheel) max_wheel = std::max(max_wheel, std::abs(w.v_mps));
  std::printf("push 300 N x 0.1 s: body moved (%.3f, %.3f) m, max wheel speed %.4f m/s\n",
              d.x(), d.y(), max_wheel);
  EXPECT_GT(d.y(), 0.03);
  EXPECT_LT(std::abs(d.x()), 0.5 * d.y());
  EXPECT_LT(max_wheel, 0.1);
  ASSERT_EQ(sim.faultTimeline().size(), 1u);
  EXPECT_DOUBLE_EQ(sim.faultTimeline()[0].params.at("force_n"), 300);
  EXPECT_FALSE(sim.faultTimeline()[0].truth.empty());
  // A weak push does not beat static friction: nothing moves.
  SimConfig weak = c;
  weak.faults = {{"collision", 1.0, 1.3, {{"force_n", 50}}}};
  Simulator sim2(weak);
  runAll(sim2);
  EXPECT_LT((sim2.truth().back().T_w_b.p - sim2.truth().front().T_w_b.p).norm(), 0.01);
}

double meanGrey(const cv::Mat& bgr) {
  const cv::Scalar m = cv::mean(bgr);
  return (m[0] + m[1] + m[2]) / 3;
}

TEST(NewFaults, LightChangeDimsTheRenderedSceneAndFlickers) {
  ModelPtr m = loadScene(test::assetPath("worlds/darkroom.xml"), test::assetPath("robot/robot.xml"));
  DataPtr d(mj_makeData(m.get()));
  DiffDriveRobot robot(m.get());
  robot.place(m.get(), d.get(), 0, 0, 0);
  LightFaults lights({{"light_change", 1.0, 2.0, {{"scale", 0.05}}},
                      {"light_change", 3.0, 5.0, {{"scale", 0.2}, {"period_s", 1.0}}}});
  lights.bind(m.get());
  Renderer r(m.get(), 160, 120);
  cv::Mat rgb, depth;
  auto meanAt = [&](double t) {
    lights.apply(m.get(), t);
    r.render(m.get(), d.get(), robot.cameraId(), rgb, depth);
    return meanGrey(rgb);
  };
  const double before = meanAt(0.5), dark = meanAt(1.5), after = meanAt(2.5);
  std::printf("light_change: mean %.1f before, %.1f at scale 0.05, %.1f after\n", before, dark,
              after);
  EXPECT_GT(before, 10 * dark);
  EXPECT_NEAR(after, before, 0.5);
  EXPECT_DOUBLE_EQ(lights.scale(3.2), 0.2);  // first half of each flicker period: dim
  EXPECT_DOUBLE_EQ(lights.scale(3.7), 1.0);
  EXPECT_DOUBLE_EQ(lights.scale(4.2), 0.2);
  EXPECT_LT(meanAt(4.2), 0.5 * meanAt(4.7));
}

// Counts of each stream inside and outside [1, 2).
struct Counts {
  int imu_in = 0, imu_out = 0, wheel_in = 0, wheel_out = 0, rgbd_in = 0, rgbd_out = 0;
};

Counts countStreams(const std::vector<FaultSpec>& faults) {
  SimConfig c = flatConfig(3.0);
  c.camera.enabled = true;
  c.camera.width = 80;
  c.camera.height = 60;
  c.faults = faults;
  Simulator sim(c);
  const auto s = runAll(sim);
  Counts n;
  for (const Measurement& x : s.all) {
    const double t = toSec(timeOf(x));
    const bool in = t >= 1.0 && t < 2.0;
    if (std::holds_alternative<ImuSample>(x)) (in ? n.imu_in : n.imu_out)++;
    if (std::holds_alternative<WheelSample>(x)) (in ? n.wheel_in : n.wheel_out)++;
    if (std::holds_alternative<RgbdFrame>(x)) (in ? n.rgbd_in : n.rgbd_out)++;
  }
  return n;
}

TEST(NewFaults, DropoutsRemoveExactlyTheirStreamInTheWindow) {
  const Counts ref = countStreams({});
  const Counts n = countStreams({{"imu_dropout", 1.0, 2.0, {}},
                                 {"wheel_dropout", 1.0, 2.0, {}},
                                 {"camera_dropout", 1.0, 2.0, {}}});
  std::printf("dropouts: imu %d/%d, wheel %d/%d, rgbd %d/%d in window (ref %d, %d, %d)\n",
              n.imu_in, n.imu_out, n.wheel_in, n.wheel_out, n.rgbd_in, n.rgbd_out, ref.imu_in,
              ref.wheel_in, ref.rgbd_in);
  EXPECT_EQ(n.imu_in, 0);
  EXPECT_EQ(n.wheel_in, 0);
  EXPECT_EQ(n.rgbd_in, 0);
  EXPECT_EQ(ref.imu_in, 200);
  EXPECT_EQ(ref.wheel_in, 25);
  EXPECT_EQ(ref.rgbd_in, 15);
  EXPECT_EQ(n.imu_out, ref.imu_out);
  EXPECT_EQ(n.wheel_out, ref.wheel_out);
  EXPECT_EQ(n.rgbd_out, ref.rgbd_out);
  const Counts only_imu = countStreams({{"imu_dropout", 1.0, 2.0, {}}});
  EXPECT_EQ(only_imu.wheel_in, ref.wheel_in);
  EXPECT_EQ(only_imu.rgbd_in, ref.rgbd_in);
}

TEST(NewFaults, WheelNoiseBurstHasConfiguredStdOnlyInWindow) {
  SimConfig c = flatConfig(12.0);
  test::noiseFree(c);
  c.faults.push_back({"wheel_noise_burst", 2.0, 10.0, {{"v_std", 0.2}, {"omega_std", 0.5}}});
  Simulator sim(c);
  const auto s = runAll(sim);
  double sv = 0, sw = 0, out_max = 0;
  int n = 0;
  for (const WheelSample& w : s.wheel) {
    const double t = toSec(w.t_ns);
    if (t >= 2.0 && t < 10.0) {
      sv += w.v_mps * w.v_mps;
      sw += w.omega_radps * w.omega_radps;
      ++n;
    } else {
      out_max = std::max(out_max, std::abs(w.v_mps));
    }
  }
  const double std_v = std::sqrt(sv / n), std_w = std::sqrt(sw / n);
  std::printf("wheel_noise_burst: std v %.3f m/s, omega %.3f rad/s (%d samples), outside max %.4f\n",
              std_v, std_w, n, out_max);
  EXPECT_EQ(n, 200);
  EXPECT_NEAR(std_v, 0.2, 0.03);
  EXPECT_NEAR(std_w, 0.5, 0.075);
  EXPECT_LT(out_max, 0.005);
}

TEST(NewFaults, DynamicObjectsWalkOnlyInsideWindows) {
  FaultInjector f({{"dynamic_objects", 2.0, 4.0, {}}, {"dynamic_objects", 6.0, 7.0, {}}});
  EXPECT_DOUBLE_EQ(f.peopleTime(1.0), 0.0);
  EXPECT_DOUBLE_EQ(f.peopleTime(3.0), 1.0);
  EXPECT_DOUBLE_EQ(f.peopleTime(5.0), 2.0);
  EXPECT_DOUBLE_EQ(f.peopleTime(6.5), 2.5);
  EXPECT_DOUBLE_EQ(f.peopleTime(9.0), 3.0);
  EXPECT_TRUE(f.peopleVisible(1.0));  // in view, standing
  FaultInjector none({});
  EXPECT_DOUBLE_EQ(none.peopleTime(5.0), 5.0);
}

// Moving-object masks: walkers in view are "moving" only while they walk.
TEST(NewFaults, SegmentMasksMarkWalkersOnlyWhileTheyWalk) {
  SimConfig c;
  c.world_path = test::assetPath("worlds/hall.xml");
  c.robot_path = test::assetPath("robot/robot.xml");
  c.duration_s = 3.0;
  c.camera.width = 160;
  c.camera.height = 120;
  c.faults = {{"dynamic_objects", 1.0, 2.0, {}}};
  Simulator sim(c);
  sim.enableSegmentation(true);
  std::vector<Measurement> out;
  int frames = 0, moving_in = 0, moving_out = 0;
  while (sim.next(out)) {
    for (const Measurement& x : out) {
      const auto* f = std::get_if<RgbdFrame>(&x);
      if (!f) continue;
      cv::Mat mask;
      ASSERT_TRUE(sim.takeSegment(f->t_ns, mask));
      ASSERT_EQ(mask.type(), CV_8UC1);
      const double t = toSec(f->t_ns);
      (t >= 1.0 && t < 2.0 ? moving_in : moving_out) += cv::countNonZero(mask);
      ++frames;
      EXPECT_FALSE(sim.takeSegment(f->t_ns, mask));
    }
    out.clear();
  }
  std::printf("segment masks: %d frames, moving pixels %d inside, %d outside the window\n",
              frames, moving_in, moving_out);
  EXPECT_EQ(frames, 46);
  EXPECT_GT(moving_in, 1000);
  EXPECT_EQ(moving_out, 0);
}

TEST(NewFaults, TimelineCarriesParamsAndTruthToJsonl) {
  FaultInjector f({{"wheel_noise_burst", 1.0, 2.0, {{"v_std", 0.3}}}, {"light_change", 0, 1, {}}});
  ASSERT_EQ(f.timeline().size(), 2u);
  const std::string path = ::testing::TempDir() + "/gf_faults_timeline.jsonl";
  writeFaultTimeline(path, f.timeline());
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_NE(line.find("\"type\":\"wheel_noise_burst\""), std::string::npos) << line;
  EXPECT_NE(line.find("\"params\":{\"v_std\":0.3}"), std::string::npos) << line;
  EXPECT_NE(line.find("\"truth\":\"extra white noise"), std::string::npos) << line;
  std::getline(in, line);
  EXPECT_NE(line.find("\"params\":{}"), std::string::npos) << line;
}

}  // namespace
}  // namespace gf::sim
