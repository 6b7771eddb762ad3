// Verdicts of the moving-consistency check (#7): which landmarks are reported, with which
// observation, and whether the check judged / removed them.
#include "estimator/monitors/consistency_verdicts.hpp"

#include <gtest/gtest.h>

namespace gf {
namespace {

constexpr double kF = 300.0, kC = 160.0;  // pinhole used for the pixels, px

FeatureObs obsOf(int id, const Eigen::Vector3d& P_c) {
  FeatureObs o;
  o.id = id;
  o.xy1 = P_c / P_c.z();
  o.uv = cv::Point2f(static_cast<float>(kF * o.xy1.x() + kC), static_cast<float>(kF * o.xy1.y() + kC));
  o.depth_m = P_c.z();
  return o;
}

class Verdicts : public ::testing::Test {
 protected:
  // Camera (identity rotation, looking along +z) moving 0.1 m along x per frame; frames 1..3.
  // Landmark 1 static at (0, 0, 3); landmark 2 walks 0.3 m per frame along x; landmark 3 only
  // in frames 1-2 (lost); landmark 4 new in frame 3.
  void SetUp() override {
    for (FrameId k = 1; k <= 3; ++k) {
      const Eigen::Vector3d c(0.1 * static_cast<double>(k - 1), 0, 0);
      poses_[k] = Pose(Eigen::Quaterniond::Identity(), c);
      times_[k] = 1000 * static_cast<TimeNs>(k);
      FrameFeatures ff;
      ff.features.push_back(obsOf(1, Eigen::Vector3d(0, 0, 3) - c));
      ff.features.push_back(obsOf(2, Eigen::Vector3d(0.3 * static_cast<double>(k - 1), 0.2, 3) - c));
      if (k <= 2) ff.features.push_back(obsOf(3, Eigen::Vector3d(-0.5, 0, 4) - c));
      if (k == 3) ff.features.push_back(obsOf(4, Eigen::Vector3d(0.5, 0, 2) - c));
      fm_.addFrame(k, ff);
    }
    fm_.initDepths(poses_);
  }
  FeatureManager fm_{FeatureManagerOptions{}};
  CameraPoses poses_;
  std::unordered_map<FrameId, TimeNs> times_;
};

TEST_F(Verdicts, ReportsNewestObservationsAndJudgements) {
  const ConsistencyResult r = checkConsistency(fm_, poses_, ConsistencyOptions{});
  ASSERT_EQ(r.judged, (std::vector<int>{1, 2}));  // 3 and 4 have < 3 observations
  ASSERT_EQ(r.dynamic, (std::vector<int>{2}));
  const std::vector<FeatureVerdict> v = consistencyVerdicts(fm_, r, 3, times_);
  ASSERT_EQ(v.size(), 3u);  // 1, 2, 4 are in frame 3; 3 is neither in it nor judged
  EXPECT_EQ(v[0].id, 1);
  EXPECT_TRUE(v[0].judged);
  EXPECT_FALSE(v[0].dynamic);
  EXPECT_EQ(v[0].n_obs, 3);
  EXPECT_EQ(v[0].t_ns, 3000);
  EXPECT_NEAR(v[0].u, kF * (-0.2 / 3) + kC, 1e-3);  // the frame-3 pixel, not the anchor's
  EXPECT_NEAR(v[0].v, kC, 1e-3);
  EXPECT_EQ(v[1].id, 2);
  EXPECT_TRUE(v[1].judged);
  EXPECT_TRUE(v[1].dynamic);
  EXPECT_EQ(v[2].id, 4);
  EXPECT_FALSE(v[2].judged);
  EXPECT_FALSE(v[2].dynamic);
  EXPECT_EQ(v[2].n_obs, 1);
}

TEST_F(Verdicts, JudgedLandmarkOutsideTheNewestFrameKeepsItsOwnObservation) {
  ConsistencyResult r;  // as if the check had judged landmark 3 (seen in frames 1-2 only)
  r.judged = {3};
  r.dynamic = {3};
  const std::vector<FeatureVerdict> v = consistencyVerdicts(fm_, r, 3, times_);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[2].id, 3);
  EXPECT_EQ(v[2].t_ns, 2000);  // its newest observation is in frame 2
  EXPECT_TRUE(v[2].dynamic);
  times_.erase(2);  // a frame without a known time: the observation is skipped
  EXPECT_EQ(consistencyVerdicts(fm_, r, 3, times_).size(), 3u);
}

}  // namespace
}  // namespace gf
