#include "estimator/backend/feature_manager.hpp"

#include <gtest/gtest.h>

namespace gf {
namespace {

FrameFeatures frameSeeing(const std::vector<Eigen::Vector3d>& P_w, const Pose& T_w_c, bool depth) {
  FrameFeatures ff;
  for (std::size_t k = 0; k < P_w.size(); ++k) {
    const Eigen::Vector3d P = T_w_c.inverse() * P_w[k];
    FeatureObs o;
    o.id = static_cast<int>(k);
    o.xy1 = P / P.z();
    o.depth_m = depth ? P.z() : 0.0;
    ff.features.push_back(o);
  }
  return ff;
}

TEST(FeatureManager, DepthInitTriangulationAndReanchor) {
  const std::vector<Eigen::Vector3d> P_w = {{0.3, -0.2, 3.0}, {-0.5, 0.1, 4.0}, {0.0, 0.4, 2.5}};
  CameraPoses T;
  T[1] = Pose();
  T[2] = Pose(Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY())), Eigen::Vector3d(0.4, 0, 0.1));
  T[3] = Pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.8, 0.05, 0.2));
  for (bool use_depth : {true, false}) {
    FeatureManager fm(FeatureManagerOptions{0.1, 10.0, use_depth, 1.0});
    EXPECT_EQ(fm.addFrame(1, frameSeeing(P_w, T[1], true)), 0);
    EXPECT_EQ(fm.addFrame(2, frameSeeing(P_w, T[2], true)), 3);
    fm.initDepths(T);
    for (const auto& kv : fm.landmarks()) {
      ASSERT_TRUE(kv.second.initialised);
      EXPECT_EQ(kv.second.from_depth, use_depth);
      EXPECT_LT((fm.worldPoint(kv.second, T) - P_w[static_cast<std::size_t>(kv.first)]).norm(), 1e-6);
    }
    fm.addFrame(3, frameSeeing(P_w, T[3], false));
    fm.removeFrame(1, T);  // anchor moves to frame 2, depth transferred
    for (const auto& kv : fm.landmarks()) {
      EXPECT_EQ(kv.second.anchor(), 2u);
      EXPECT_EQ(kv.second.obs.size(), 2u);
      EXPECT_LT((fm.worldPoint(kv.second, T) - P_w[static_cast<std::size_t>(kv.first)]).norm(), 1e-6);
    }
    EXPECT_EQ(fm.observationCount(), 6u);
    fm.removeObservation(0, 3, T);
    fm.removeLost(3);  // landmark 0 now has a single observation outside the newest frame
    EXPECT_EQ(fm.landmarks().count(0), 0u);
    EXPECT_EQ(fm.landmarks().size(), 2u);
  }
}

TEST(FeatureManager, ParallaxIsMeanNormalizedDisplacement) {
  FeatureManager fm(FeatureManagerOptions{});
  FrameFeatures a, b;
  for (int k = 0; k < 4; ++k) {
    FeatureObs o;
    o.id = k;
    o.xy1 = Eigen::Vector3d(0.1 * k, 0, 1);
    a.features.push_back(o);
    o.xy1.x() += 0.01 * (k + 1);
    b.features.push_back(o);
  }
  fm.addFrame(10, a);
  fm.addFrame(11, b);
  int n = 0;
  EXPECT_NEAR(fm.meanParallax(10, 11, &n), 0.025, 1e-12);
  EXPECT_EQ(n, 4);
}

}  // namespace
}  // namespace gf
