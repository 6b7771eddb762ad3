#include "estimator/monitors/depth_validation.hpp"

#include <cstdio>

#include <gtest/gtest.h>

#include "estimator/monitors/consistency_check.hpp"

namespace gf {
namespace {

// Two cameras 0.5 m apart along x looking along z; landmark 0 at P (static), observed by both.
struct TwoViews {
  CameraPoses T;
  FeatureManager fm{FeatureManagerOptions{}};
  TwoViews(const Eigen::Vector3d& P, double depth_reading, const Eigen::Vector3d& P_seen_by_1) {
    T[1] = Pose();
    T[2] = Pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.5, 0, 0));
    Landmark l;
    l.id = 0;
    LandmarkObs a, b;
    a.frame = 1;
    a.xy1 = P / P.z();
    a.depth_m = depth_reading;
    const Eigen::Vector3d Pc = T[2].inverse() * P_seen_by_1;
    b.frame = 2;
    b.xy1 = Pc / Pc.z();
    l.obs = {a, b};
    l.inv_depth[0] = 1.0 / P.z();
    l.initialised = true;
    fm.landmarks()[0] = l;
  }
};

TEST(DepthValidation, TriangulationRecoversDepthAndAgreementFixesIt) {
  const Eigen::Vector3d P(0.3, -0.2, 4.0);
  TwoViews ok(P, 4.01, P);
  double ang = 0;
  const double d = triangulateAnchorDepth(ok.fm.landmarks().at(0), 1, ok.T, &ang);
  std::printf("triangulated depth %.6f m (true 4.0) at %.2f deg\n", d, ang);
  EXPECT_NEAR(d, 4.0, 1e-9);
  EXPECT_GT(ang, 3.0);
  DepthValidationResult r = validateDepths(ok.fm, ok.T, DepthValidationOptions{});
  EXPECT_EQ(r.validated, 1);
  EXPECT_TRUE(ok.fm.landmarks().at(0).depth_fixed);
  EXPECT_NEAR(ok.fm.landmarks().at(0).inv_depth[0], 1 / 4.01, 1e-12);
  // camera depth off by 0.3 m (sigma at 4 m = 0.043 m): not fixed
  TwoViews bad(P, 4.3, P);
  r = validateDepths(bad.fm, bad.T, DepthValidationOptions{});
  EXPECT_EQ(r.validated, 0);
  EXPECT_EQ(r.disagreed, 1);
  EXPECT_FALSE(bad.fm.landmarks().at(0).depth_fixed);
  // out-of-range reading
  TwoViews far(P, 12.0, P);
  EXPECT_EQ(validateDepths(far.fm, far.T, DepthValidationOptions{}).out_of_range, 1);
}

TEST(ConsistencyCheck, MovingPointIsDynamicStaticIsNot) {
  const Eigen::Vector3d P(0.3, -0.2, 4.0);
  TwoViews still(P, 4.0, P);
  EXPECT_EQ(checkConsistency(still.fm, still.T, ConsistencyOptions{}).checked, 0);  // min_obs 3
  ConsistencyOptions o;
  o.min_obs = 2;
  ConsistencyResult r = checkConsistency(still.fm, still.T, o);
  EXPECT_EQ(r.checked, 1);
  EXPECT_TRUE(r.dynamic.empty());
  // the point moved 0.2 m sideways between the views: 0.2 / 4 * 600 = 30 px
  TwoViews moved(P, 4.0, P + Eigen::Vector3d(0.2, 0, 0));
  r = checkConsistency(moved.fm, moved.T, o);
  std::printf("moving point: mean reprojection %.1f px at focal 600\n", r.max_reproj_px);
  ASSERT_EQ(r.dynamic.size(), 1u);
  EXPECT_NEAR(r.max_reproj_px, 30.0, 1.0);
  // 3-D test: the second view's depth reading lands 3 m away
  TwoViews depth_jump(P, 4.0, P);
  depth_jump.fm.landmarks().at(0).obs[1].depth_m = 7.0;
  EXPECT_EQ(checkConsistency(depth_jump.fm, depth_jump.T, o).dynamic.size(), 1u);
}

}  // namespace
}  // namespace gf
