// Detection truth from labels.csv (wheel_invalid of physical slip without a fault window).
#include <fstream>

#include <gtest/gtest.h>

#include "estimator/io/strict_yaml.hpp"
#include "scenarios/run/detection.hpp"
#include "scenarios/run/sim_truth.hpp"

namespace gf {
namespace {

std::string writeLabelsFile(const std::string& name, const std::string& body) {
  std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << "t_ns,stream,stationary,wheel_invalid,camera_degraded\n" << body;
  return path;
}

Event pointEvent(const std::string& type, double t) { return Event{toNs(t), type}; }

TEST(LabelTruth, ReadsCameraRowsOnly) {
  const auto path = writeLabelsFile("labels_rows.csv",
                                    "0,wheel,1,1,0\n100000000,rgbd,1,0,0\n150000000,wheel,0,1,0\n"
                                    "200000000,rgbd,0,1,1\n");
  const auto l = readFrameLabels(path);
  ASSERT_EQ(l.size(), 2u);
  EXPECT_DOUBLE_EQ(l[0].t, 0.1);
  EXPECT_TRUE(l[0].stationary);
  EXPECT_FALSE(l[0].wheel_invalid);
  EXPECT_TRUE(l[1].wheel_invalid);
  EXPECT_TRUE(l[1].camera_degraded);
}

TEST(LabelTruth, MalformedRowNamesFileAndLine) {
  const auto path = writeLabelsFile("labels_bad.csv", "100000000,rgbd,1,0\n");
  try {
    readFrameLabels(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("labels_bad.csv:2"), std::string::npos) << e.what();
  }
}

TEST(LabelTruth, WindowsSpanFlaggedFrames) {
  std::vector<FrameLabel> l;
  const bool flags[] = {false, true, true, false, true};
  l.reserve(5);
  for (int i = 0; i < 5; ++i) l.push_back({0.1 * i, false, flags[i], false});
  const auto w = labelWindows(l, "wheel_invalid");
  ASSERT_EQ(w.size(), 2u);
  EXPECT_DOUBLE_EQ(w[0].first, 0.1);
  EXPECT_DOUBLE_EQ(w[0].second, 0.1 * 3);  // the next unflagged frame
  EXPECT_DOUBLE_EQ(w[1].first, 0.4);
  EXPECT_GT(w[1].second, 0.4);
  EXPECT_TRUE(labelWindows(l, "camera_degraded").empty());
  EXPECT_THROW(labelWindows(l, "wheel_slip"), std::invalid_argument);
  EXPECT_TRUE(isLabelTruth("wheel_invalid"));
  EXPECT_FALSE(isLabelTruth("wheel_slip"));
}

TEST(LabelTruth, GradesPointEventsPerFrame) {
  std::vector<FrameLabel> l;
  std::vector<double> frames;
  for (int i = 0; i < 10; ++i) {  // frames 3..6 slip
    l.push_back({0.1 * i, false, i >= 3 && i <= 6, false});
    frames.push_back(0.1 * i);
  }
  DetectionSpec spec;
  spec.truth = "wheel_invalid";
  spec.event = "wheel_anomaly";
  // Flags frames 4, 5 (hits) and 8 (false alarm).
  const std::vector<Event> ev = {pointEvent("wheel_anomaly", 0.4), pointEvent("wheel_anomaly", 0.5),
                                 pointEvent("wheel_anomaly", 0.8), pointEvent("stationary", 0.6)};
  const auto r = gradeDetection(spec, frames, ev, labelWindows(l, spec.truth));
  EXPECT_EQ(r.truth_frames, 4);
  EXPECT_EQ(r.hits, 2);
  EXPECT_EQ(r.false_alarms, 1);
  EXPECT_DOUBLE_EQ(r.recall, 0.5);
  EXPECT_NEAR(r.precision, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(r.latency_s, 0.1, 1e-9);
}

}  // namespace
}  // namespace gf
