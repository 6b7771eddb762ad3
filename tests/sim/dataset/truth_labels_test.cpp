// Per-wheel contact truth (Simulator::wheelTruth) and the truth files / labels written next to
// a dataset (sim/dataset/truth_labels.hpp).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/dataset/truth_labels.hpp"
#include "sim/simulator.hpp"
#include "tests/sim/core/sim_test_util.hpp"

namespace gf::sim {
namespace {

std::vector<std::string> readLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

const WheelTruthSample& at(const std::vector<WheelTruthSample>& w, double t_s) {
  for (const WheelTruthSample& s : w)
    if (s.t_ns >= toNs(t_s)) return s;
  return w.back();
}

TEST(WheelTruth, RollingMatchesLiftedSpinsSlippingExceeds) {
  SimConfig c = test::flatConfig(6.0);
  test::noiseFree(c);
  c.route.commands = {{0.5, 6.0, 0.5, 0.0}};
  c.faults = {{"suspension", 3.0, 5.0, {}}};
  Simulator sim(c);
  test::runAll(sim);
  const auto& w = sim.wheelTruth();
  ASSERT_EQ(w.size(), 601u);  // every 10 ms, 0 .. 6 s
  const WheelTruthSample& roll = at(w, 2.5), &lift = at(w, 4.0);
  std::printf("rolling: rim %.3f ground %.3f contact %d; lifted: rim %.3f ground %.3f contact %d\n",
              roll.rim_mps[0], roll.ground_mps[0], roll.contact[0], lift.rim_mps[0],
              lift.ground_mps[0], lift.contact[0]);
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(roll.contact[k]);
    EXPECT_NEAR(roll.rim_mps[k], 0.5, 0.03);
    EXPECT_NEAR(roll.rim_mps[k], roll.ground_mps[k], 0.02);
    EXPECT_FALSE(lift.contact[k]);
    EXPECT_GT(lift.rim_mps[k], 0.3);
    EXPECT_LT(std::abs(lift.ground_mps[k]), 0.01);
  }
  const std::vector<FaultEvent> none;
  EXPECT_FALSE(wheelInvalidAt(toNs(2.5), none, w));
  EXPECT_TRUE(wheelInvalidAt(toNs(4.0), none, w));           // from the wheel truth alone
  EXPECT_TRUE(wheelInvalidAt(toNs(4.0), sim.faultTimeline(), {}));  // from the timeline alone
  EXPECT_FALSE(stationaryAt(sim.truth(), toNs(2.5)));
  EXPECT_TRUE(stationaryAt(sim.truth(), toNs(4.5)));
  EXPECT_TRUE(stationaryAt(sim.truth(), toNs(0.2)));

  // Slippery floor under hard acceleration: rim faster than the ground.
  SimConfig s = c;
  s.faults = {{"wheel_slip", 0.5, 3.0, {{"friction", 0.03}}}};
  Simulator slip(s);
  test::runAll(slip);
  const WheelTruthSample& sl = at(slip.wheelTruth(), 1.5);
  std::printf("slipping: rim %.3f ground %.3f\n", sl.rim_mps[0], sl.ground_mps[0]);
  EXPECT_TRUE(sl.contact[0]);
  EXPECT_GT(sl.rim_mps[0] - sl.ground_mps[0], 0.1);
}

TEST(TruthLabels, FilesHaveOneRowPerSampleAndConsistentFrames) {
  SimConfig c = test::flatConfig(2.0);
  c.route.commands = {{1.0, 2.0, 0.4, 0.3}};
  c.faults = {{"darkness", 0.5, 1.0, {}}};
  Simulator sim(c);
  const auto st = test::runAll(sim);
  const std::string dir = ::testing::TempDir();
  writeFrameTruth(dir, sim.truth(), sim.calibration());
  writeWheelTruth(dir + "/wheel_truth.csv", sim.wheelTruth());
  LabelTimes times;
  for (const WheelSample& w : st.wheel) times.wheel.push_back(w.t_ns);
  times.rgbd = {toNs(0.2), toNs(0.7), toNs(1.5)};
  writeLabels(dir + "/labels.csv", times, sim.truth(), sim.faultTimeline(), sim.wheelTruth());

  const auto cam = readLines(dir + "/groundtruth_cam.tum");
  const auto imu = readLines(dir + "/groundtruth_imu.tum");
  const auto wt = readLines(dir + "/wheel_truth.csv");
  const auto lab = readLines(dir + "/labels.csv");
  EXPECT_EQ(cam.size(), imu.size());
  EXPECT_GE(cam.size(), sim.truth().size());
  EXPECT_EQ(wt.size(), sim.wheelTruth().size() + 1);
  ASSERT_EQ(lab.size(), times.wheel.size() + times.rgbd.size() + 1);
  EXPECT_EQ(lab[0], "t_ns,stream,stationary,wheel_invalid,camera_degraded");
  // The camera line of the last truth sample: body pose * T_b_c.
  const TruthSample& last = sim.truth().back();
  const Pose T_w_c = last.T_w_b * (sim.calibration().T_b_i * sim.calibration().T_i_c);
  std::istringstream in(cam.back());
  double t, x, y, z;
  in >> t >> x >> y >> z;
  EXPECT_NEAR(t, toSec(last.t_ns), 1e-9);
  EXPECT_NEAR(x, T_w_c.p.x(), 1e-6);
  EXPECT_NEAR(z, T_w_c.p.z(), 1e-6);
  int still = 0, dark = 0;
  for (std::size_t i = 1; i < lab.size(); ++i) {
    std::vector<std::string> col;
    std::istringstream row(lab[i]);
    for (std::string f; std::getline(row, f, ',');) col.push_back(f);
    ASSERT_EQ(col.size(), 5u) << lab[i];
    still += col[2] == "1";
    if (col[1] == "rgbd") dark += col[4] == "1";
  }
  EXPECT_EQ(dark, 1);  // only the frame at 0.7 s lies inside the darkness window
  EXPECT_GT(still, 10);
}

}  // namespace
}  // namespace gf::sim
