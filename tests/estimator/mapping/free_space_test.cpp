// Ghost removal beyond plain carving: the free-space memory (space seen empty before a
// person walked in) and the transient rule (hit only briefly, then seen through).
#include "estimator/mapping/free_space_grid.hpp"

#include <gtest/gtest.h>

#include "estimator/mapping/dense_map.hpp"
#include "estimator/mapping/free_space.hpp"
#include "synthetic_scene.hpp"

namespace gf {
namespace {

using test::lookingX;
using test::render;
using test::Scene;
using test::smallCamera;

constexpr TimeNs kMs = 1'000'000;

MapOptions options() {
  MapOptions o;
  o.enabled = true;
  o.voxel_size_m = 0.05;
  o.pixel_stride = 1;
  o.min_observations = 3;
  return o;
}

// Map points with x in (x_lo, x_hi) and z above z_min (the box's lower part is next to the floor,
// which keeps its space "unknown" for the free-space memory and unseen-through for carving).
int pointsNear(const DenseMap& map, double x_lo, double x_hi, double z_min = 0.5) {
  int n = 0;
  for (const auto& p : map.points())
    if (p.p.x() > x_lo && p.p.x() < x_hi && p.p.z() > z_min) ++n;
  return n;
}

TEST(FreeSpaceGrid, MarksOpenSpaceButNeverCellsHoldingOrNearASurface) {
  const MapOptions o = options();
  const CameraModel cam(smallCamera());
  const Pose T = lookingX({0, 0, 1});
  FreeSpaceGrid g(0.12);
  const RgbdFrame f = render(Scene{}, smallCamera(), T, 1);
  EXPECT_GT(g.markFree(carvingDepth(f.depth, cam, o), cam, T, o), 100u);
  EXPECT_EQ(g.freeCount({1.5f, 0.05f, 1.0f}), 1);   // 1.5 m of air in front of the wall
  EXPECT_EQ(g.freeCount({3.0f, 0.05f, 1.0f}), 0);   // the wall's cell
  EXPECT_EQ(g.freeCount({2.9f, 0.05f, 1.0f}), 0);   // within the cell radius + margin of it
  EXPECT_EQ(g.freeCount({1.5f, 0.05f, 0.02f}), 0);  // the floor's cell
  EXPECT_GT(g.memoryBytes(), 0u);
}

TEST(FreeSpaceGrid, AThinPostOffTheCellCentreKeepsTheCellUnknown) {
  const MapOptions o = options();
  const CameraModel cam(smallCamera());
  const Pose T = lookingX({0, 0, 1});
  Scene post;  // 2 cm post inside cell [1.44, 1.56) x [0, 0.12) x [0.96, 1.08), off its centre
  post.has_box = true;
  post.box = {{1.49, 0.09, 0.0}, {1.51, 0.11, 2.0}};
  FreeSpaceGrid g(0.12);
  g.markFree(carvingDepth(render(post, smallCamera(), T, 2).depth, cam, o), cam, T, o);
  EXPECT_EQ(g.freeCount({1.5f, 0.05f, 1.0f}), 0);
  EXPECT_EQ(g.freeCount({1.5f, -0.4f, 1.0f}), 1);  // air beside it is still free
}

TEST(FreeSpaceGrid, PyramidLevelsAreLowerBoundsAndUnknownWins) {
  cv::Mat d(8, 8, CV_32FC1, cv::Scalar(3.0f));
  d.at<float>(0, 0) = 1.0f;
  d.at<float>(7, 7) = 0.0f;  // unknown
  const auto pyr = minPyramid(d, 3);
  ASSERT_EQ(pyr.size(), 3u);
  EXPECT_FLOAT_EQ(pyr[1].at<float>(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(pyr[1].at<float>(3, 3), 0.0f);
  EXPECT_FLOAT_EQ(pyr[1].at<float>(0, 3), 3.0f);
  EXPECT_FLOAT_EQ(pyr[2].at<float>(0, 0), 0.0f);  // 3x3 at level 2 reaches the unknown corner
}

// A person walks into space the camera saw empty, is seen by three keyframes in a row, and the
// robot never looks there again: carving cannot reach it, the free-space memory does.
TEST(DenseMapGhosts, PersonInSpaceSeenEmptyBeforeIsNotExported) {
  Scene empty, person;
  person.has_box = true;
  for (double cell : {0.12, 0.0}) {
    MapOptions o = options();
    o.free_cell_m = cell;
    o.transient_span_s = 0;  // this test: the free-space memory alone
    DenseMap map(o, smallCamera());
    const Pose T = lookingX({0, 0, 1});
    for (int k = 0; k < 5; ++k) map.fuseKeyframe(k, render(empty, smallCamera(), T, 10 + k, k * 400 * kMs), T);
    for (int k = 0; k < 3; ++k)
      map.fuseKeyframe(5 + k, render(person, smallCamera(), T, 20 + k, (3000 + 67 * k) * kMs), T);
    if (cell > 0) {
      EXPECT_EQ(pointsNear(map, 1.0, 2.0), 0);
      EXPECT_GT(map.stats().born_carved, 100u);
      EXPECT_GT(map.stats().free_cells, 100u);
    } else {
      EXPECT_GT(pointsNear(map, 1.0, 2.0), 50);  // without it the ghost stays
    }
    EXPECT_GT(pointsNear(map, 2.95, 3.05), 500);  // the wall (behind and beside) stays
  }
}

// Hit within 0.13 s, then seen through once: transient. A box seen over 2 s and then seen
// through once is not (it might be the view, not the box, that is wrong).
TEST(DenseMapGhosts, BrieflySeenThenSeenThroughIsTransientLongSeenIsNot) {
  Scene empty, person;
  person.has_box = true;
  for (int spacing_ms : {67, 1000}) {
    for (double span : {0.5, 0.0}) {
      MapOptions o = options();
      o.free_cell_m = 0;
      o.transient_span_s = span;
      DenseMap map(o, smallCamera());
      const Pose T = lookingX({0, 0, 1});
      for (int k = 0; k < 3; ++k)
        map.fuseKeyframe(k, render(person, smallCamera(), T, 30 + k, k * spacing_ms * kMs), T);
      map.fuseKeyframe(3, render(empty, smallCamera(), T, 40, (3 * spacing_ms) * kMs), T);
      const bool removed = span > 0 && spacing_ms < 200;
      if (removed) EXPECT_EQ(pointsNear(map, 1.0, 2.0), 0) << spacing_ms << " " << span;
      else EXPECT_GT(pointsNear(map, 1.0, 2.0), 50) << spacing_ms << " " << span;
    }
  }
}

}  // namespace
}  // namespace gf
