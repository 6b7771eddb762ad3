#include "estimator/mapping/dense_map.hpp"

#include <gtest/gtest.h>

#include "synthetic_scene.hpp"

namespace gf {
namespace {

using test::lookingX;
using test::render;
using test::Scene;
using test::smallCamera;

MapOptions testOptions() {
  MapOptions o;
  o.enabled = true;
  o.voxel_size_m = 0.05;
  o.pixel_stride = 1;
  o.min_observations = 1;
  return o;
}

TEST(DenseMap, PlaneAndBoxFusedFromKnownPosesLieOnTheSurfaces) {
  Scene s;
  s.has_box = true;
  s.noise_m = 0.005;
  DenseMap map(testOptions(), smallCamera());
  for (int k = 0; k < 5; ++k) {
    const Pose T = lookingX({0.0, -0.4 + 0.2 * k, 1.0}, 0.05 * (k - 2));
    map.fuseKeyframe(k, render(s, smallCamera(), T, 100 + k), T);
  }
  const auto pts = map.points();
  ASSERT_GT(pts.size(), 1000u);
  double sum = 0, worst = 0;
  for (const auto& p : pts) {
    const double d = test::surfaceDistance(s, p.p.cast<double>());
    sum += d;
    worst = std::max(worst, d);
  }
  EXPECT_LT(sum / pts.size(), 0.004);  // voxel means average the 5 mm noise down
  EXPECT_LT(worst, 0.03);
  EXPECT_EQ(map.stats().keyframes, 5u);
  EXPECT_EQ(map.stats().live_submaps, 5u);
}

TEST(DenseMap, SameViewTwiceDoesNotDuplicateVoxels) {
  Scene s;
  DenseMap map(testOptions(), smallCamera());
  const Pose T = lookingX({0, 0, 1});
  const RgbdFrame f = render(s, smallCamera(), T, 1);
  map.fuseKeyframe(1, f, T);
  const std::size_t once = map.voxels().size();
  const std::size_t points_once = map.points().size();
  map.fuseKeyframe(2, f, T);
  EXPECT_EQ(map.voxels().size(), once);
  EXPECT_EQ(map.points().size(), points_once);
  const Voxel* v = map.voxels().find(Eigen::Vector3f(3.01f, 0.01f, 1.01f));
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->hits, 2);
  EXPECT_THROW(map.fuseKeyframe(2, f, T), std::invalid_argument);
}

TEST(DenseMap, PoseUpdateMovesTheKeyframesPoints) {
  Scene s;
  DenseMap map(testOptions(), smallCamera());
  const Pose T = lookingX({0, 0, 1});
  map.fuseKeyframe(7, render(s, smallCamera(), T, 2), T);
  const std::size_t n0 = map.points().size();
  // The optimizer moves the keyframe 0.2 m back: its wall points must follow to x = 2.8.
  Pose T2 = T;
  T2.p.x() -= 0.2;
  EXPECT_TRUE(map.updatePose(7, T2));
  EXPECT_FALSE(map.updatePose(7, T2));  // no motion: nothing to do
  int wall_old = 0, wall_new = 0;
  for (const auto& p : map.points()) {
    if (p.p.z() < 0.1f) continue;  // floor points stay on z = 0 (moved along it)
    if (std::fabs(p.p.x() - 3.0f) < 0.02f) ++wall_old;
    if (std::fabs(p.p.x() - 2.8f) < 0.02f) ++wall_new;
  }
  EXPECT_EQ(wall_old, 0);
  EXPECT_GT(wall_new, 100);
  EXPECT_NEAR(static_cast<double>(map.points().size()), static_cast<double>(n0), 0.1 * n0);
  map.freeze(7);
  EXPECT_FALSE(map.isLive(7));
  EXPECT_FALSE(map.updatePose(7, T));
  EXPECT_GT(map.points().size(), 0u);  // frozen points stay
}

TEST(DenseMap, PersonSeenOnceThenSeenThroughLeavesNoGhost) {
  Scene with_person;
  with_person.has_box = true;  // a "person" standing between camera and wall
  Scene empty;
  MapOptions o = testOptions();
  o.prune_every = 1;
  DenseMap map(o, smallCamera());
  const Pose T = lookingX({0, 0, 1});
  map.fuseKeyframe(1, render(with_person, smallCamera(), T, 3), T);
  auto onBox = [&](const std::vector<MapPoint>& pts) {
    int n = 0;
    for (const auto& p : pts)
      if (p.p.x() < 2.0f && p.p.z() > 0.1f) ++n;
    return n;
  };
  ASSERT_GT(onBox(map.points()), 50);  // min_observations 1: the person is in the map now
  for (int k = 0; k < 4; ++k) {  // pruned after misses > hits + 2
    const Pose Tk = lookingX({0, 0.05 * k, 1});
    map.fuseKeyframe(10 + k, render(empty, smallCamera(), Tk, 4 + k), Tk);
  }
  EXPECT_EQ(onBox(map.points()), 0);
  EXPECT_GT(map.stats().pruned, 0u);
  EXPECT_GT(map.stats().carved, 0u);
  // The wall behind it is intact.
  int wall = 0;
  for (const auto& p : map.points())
    if (std::fabs(p.p.x() - 3.0f) < 0.03f) ++wall;
  EXPECT_GT(wall, 500);
}

TEST(DenseMap, PersonWhoStoodThenLeftIsRemovedByConsecutiveMisses) {
  Scene person;
  person.has_box = true;
  Scene empty;
  MapOptions o = testOptions();
  o.max_miss_ratio = 10;  // the ratio alone would keep a voxel hit 5 times
  DenseMap map(o, smallCamera());
  const Pose T = lookingX({0, 0, 1});
  // Stood for 2 s (not a passing transient), then gone.
  for (int k = 0; k < 5; ++k) map.fuseKeyframe(k, render(person, smallCamera(), T, 20 + k, k * 500'000'000), T);
  auto onBox = [&]() {
    int n = 0;
    for (const auto& p : map.points())
      if (p.p.x() < 2.0f && p.p.z() > 0.1f) ++n;
    return n;
  };
  EXPECT_GT(onBox(), 50);
  map.fuseKeyframe(10, render(empty, smallCamera(), T, 30, 3'000'000'000), T);
  map.fuseKeyframe(11, render(empty, smallCamera(), T, 31, 3'500'000'000), T);
  EXPECT_GT(onBox(), 50);  // two misses in a row: still there
  map.fuseKeyframe(12, render(empty, smallCamera(), T, 32, 4'000'000'000), T);
  EXPECT_EQ(onBox(), 0);   // max_miss_run = 3
}

TEST(DenseMap, RaysWithoutReturnCarveAPersonInOpenSpace) {
  Scene person;
  person.has_box = true;
  person.wall_x = 50;  // beyond the 6 m range: no depth above the horizon
  Scene open = person;
  open.has_box = false;
  for (bool no_return : {true, false}) {
    MapOptions o = testOptions();
    o.carve_no_return = no_return;
    DenseMap map(o, smallCamera());
    const Pose T = lookingX({0, 0, 1});
    map.fuseKeyframe(1, render(person, smallCamera(), T, 3), T);
    for (int k = 0; k < 4; ++k) map.fuseKeyframe(10 + k, render(open, smallCamera(), T, 4 + k), T);
    int upper_body = 0;  // in front of open space only
    for (const auto& p : map.points())
      if (p.p.x() < 2.0f && p.p.z() > 1.02f) ++upper_body;
    if (no_return) EXPECT_EQ(upper_body, 0);
    else EXPECT_GT(upper_body, 10);
  }
}

TEST(DenseMap, MinObservationsHidesVoxelsSeenOnce) {
  Scene s;
  MapOptions o = testOptions();
  o.min_observations = 2;
  DenseMap map(o, smallCamera());
  const Pose T = lookingX({0, 0, 1});
  map.fuseKeyframe(1, render(s, smallCamera(), T, 5), T);
  EXPECT_EQ(map.points().size(), 0u);
  map.fuseKeyframe(2, render(s, smallCamera(), T, 6), T);
  EXPECT_GT(map.points().size(), 100u);
}

TEST(DenseMap, VoxelCapBoundsMemory) {
  Scene s;
  MapOptions o = testOptions();
  o.max_voxels = 200;
  DenseMap map(o, smallCamera());
  const Pose T = lookingX({0, 0, 1});
  map.fuseKeyframe(1, render(s, smallCamera(), T, 7), T);
  EXPECT_LE(map.voxels().size(), 200u);
  EXPECT_GT(map.stats().refused, 0u);
}

}  // namespace
}  // namespace gf
