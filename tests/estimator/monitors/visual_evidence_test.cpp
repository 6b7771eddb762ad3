#include "estimator/monitors/visual_evidence.hpp"

#include <gtest/gtest.h>

namespace gf {
namespace {

// Frame 1 -> 2: 40 static depth-valid features move 0.1 px (parked), 10 "walkers" move 20 px,
// 30 fixed-pattern corners without depth move 0 px (must not count).
FeatureManager parkedWithWalkers() {
  FeatureManager fm(FeatureManagerOptions{});
  for (FrameId f = 1; f <= 2; ++f) {
    FrameFeatures ff;
    ff.t_ns = static_cast<TimeNs>(f) * 66'000'000;
    for (int k = 0; k < 80; ++k) {
      FeatureObs o;
      o.id = k;
      const double shift = f == 2 ? (k < 40 ? 0.1 : k < 50 ? 20.0 : 0.0) / 600.0 : 0.0;
      o.xy1 = Eigen::Vector3d(-0.3 + 0.007 * k + shift, 0.1, 1);
      o.depth_m = k < 50 ? 3.0 : 0.0;
      ff.features.push_back(o);
    }
    fm.addFrame(f, ff);
  }
  return fm;
}

TEST(VisualEvidence, MedianParallaxIgnoresWalkersAndDepthlessCorners) {
  const FeatureManager fm = parkedWithWalkers();
  const ParallaxStats p = visualParallax(fm, 1, 2, 0.1, 10.0);
  EXPECT_EQ(p.n, 50);
  EXPECT_NEAR(p.median_px, 0.1, 1e-6);
  EXPECT_GT(p.mean_px, 0.5);  // the mean would call the parked robot moving
  EXPECT_EQ(usableFeatures(fm, 2, 0.1, 10.0), 50);
  EXPECT_EQ(usableFeatures(fm, 2, 0.1, 2.0), 0);  // out of the depth range
}

}  // namespace
}  // namespace gf
