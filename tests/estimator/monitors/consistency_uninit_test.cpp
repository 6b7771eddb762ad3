#include <gtest/gtest.h>

#include "estimator/monitors/consistency_check.hpp"

namespace gf {
namespace {

// Landmark 0 seen by two cameras 0.5 m apart along x: the anchor without a depth reading, not
// initialised; the second view reads depth z of the point it sees (P_seen_by_2).
FeatureManager uninitialisedPair(const CameraPoses& T, const Eigen::Vector3d& P,
                                 const Eigen::Vector3d& P_seen_by_2) {
  FeatureManager fm{FeatureManagerOptions{}};
  Landmark l;
  l.id = 0;
  LandmarkObs a, b;
  a.frame = 1;
  a.xy1 = P / P.z();
  const Eigen::Vector3d Pc = T.at(2).inverse() * P_seen_by_2;
  b.frame = 2;
  b.xy1 = Pc / Pc.z();
  b.depth_m = Pc.z();
  l.obs = {a, b};
  fm.landmarks()[0] = l;
  return fm;
}

TEST(ConsistencyCheck, UninitialisedLandmarkIsJudgedFromItsDepthReading) {
  CameraPoses T;
  T[1] = Pose();
  T[2] = Pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.5, 0, 0));
  const Eigen::Vector3d P(0.3, -0.2, 4.0);
  ConsistencyOptions o;
  o.min_obs = 2;
  const FeatureManager still = uninitialisedPair(T, P, P);
  EXPECT_EQ(checkConsistency(still, T, o).checked, 0);  // off by default
  o.judge_uninitialised = true;
  ConsistencyResult r = checkConsistency(still, T, o);
  EXPECT_EQ(r.checked, 1);
  EXPECT_TRUE(r.dynamic.empty());
  EXPECT_LT(r.max_reproj_px, 1e-6);
  // the point moved 0.2 m sideways between the views: 0.2 / 4 * 600 = 30 px in the anchor
  const FeatureManager moved = uninitialisedPair(T, P, P + Eigen::Vector3d(0.2, 0, 0));
  r = checkConsistency(moved, T, o);
  ASSERT_EQ(r.dynamic.size(), 1u);
  EXPECT_NEAR(r.max_reproj_px, 30.0, 1.0);
  // no depth reading at all: cannot be judged
  FeatureManager no_depth = uninitialisedPair(T, P, P);
  no_depth.landmarks().at(0).obs[1].depth_m = 0;
  EXPECT_EQ(checkConsistency(no_depth, T, o).checked, 0);
}

// Landmark `id`: a static point seen by camera 2 with depth and by camera 1 (no depth) off by
// `px` pixels at focal 600, the residual the check measures.
void addOffsetLandmark(FeatureManager* fm, const CameraPoses& T, int id, double px) {
  const Eigen::Vector3d P(0.1 * id - 1.0, 0.05 * id, 4.0);
  Landmark l;
  l.id = id;
  LandmarkObs a, b;
  a.frame = 1;
  a.xy1 = P / P.z() + Eigen::Vector3d(px / 600.0, 0, 0);
  const Eigen::Vector3d Pc = T.at(2).inverse() * P;
  b.frame = 2;
  b.xy1 = Pc / Pc.z();
  b.depth_m = Pc.z();
  l.obs = {a, b};
  fm->landmarks()[id] = l;
}

TEST(ConsistencyCheck, RelativeBoundFollowsTheMedianResidualWithinItsClamp) {
  CameraPoses T;
  T[1] = Pose();
  T[2] = Pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.5, 0, 0));
  ConsistencyOptions o;
  o.min_obs = 2;
  o.judge_uninitialised = true;
  o.reproj_px = 10.0;
  o.reproj_min_px = 6.0;
  for (const double common : {1.0, 2.0}) {
    FeatureManager fm{FeatureManagerOptions{}};
    for (int id = 0; id < 9; ++id) addOffsetLandmark(&fm, T, id, common);
    addOffsetLandmark(&fm, T, 9, 7.0);  // a slow walker: 7 px off
    o.median_k = 0;  // fixed bound: 7 px passes
    ConsistencyResult r = checkConsistency(fm, T, o);
    EXPECT_TRUE(r.dynamic.empty());
    EXPECT_DOUBLE_EQ(r.threshold_px, 10.0);
    o.median_k = 6.0;
    r = checkConsistency(fm, T, o);
    EXPECT_NEAR(r.median_reproj_px, common, 1e-6);
    if (common == 1.0) {  // 6 x 1 px = 6 px: the walker stands out
      EXPECT_NEAR(r.threshold_px, 6.0, 1e-6);
      ASSERT_EQ(r.dynamic.size(), 1u);
      EXPECT_EQ(r.dynamic[0], 9);
    } else {  // 6 x 2 px = 12 px, clamped to 10 px: a common 2 px error keeps the fixed bound
      EXPECT_NEAR(r.threshold_px, 10.0, 1e-6);
      EXPECT_TRUE(r.dynamic.empty());
    }
  }
  // the lower clamp: a perfect prediction (median 0) does not make the bound 0
  FeatureManager fm{FeatureManagerOptions{}};
  for (int id = 0; id < 9; ++id) addOffsetLandmark(&fm, T, id, 0.0);
  addOffsetLandmark(&fm, T, 9, 3.0);
  o.median_k = 6.0;
  const ConsistencyResult r = checkConsistency(fm, T, o);
  EXPECT_NEAR(r.threshold_px, 6.0, 1e-6);
  EXPECT_TRUE(r.dynamic.empty());
}

}  // namespace
}  // namespace gf
