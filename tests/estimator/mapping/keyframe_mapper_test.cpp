#include "estimator/mapping/keyframe_mapper.hpp"

#include <gtest/gtest.h>

#include "synthetic_scene.hpp"

namespace gf {
namespace {

using Window = std::vector<Estimator::WindowFrame>;

TEST(KeyframeMapper, FusesDecidedKeyframesFollowsAndFreezes) {
  MapOptions o;
  o.enabled = true;
  o.voxel_size_m = 0.05;
  o.min_observations = 1;
  KeyframeMapper mapper(o, test::smallCamera());
  test::Scene s;
  std::vector<Pose> T;
  for (int k = 0; k < 4; ++k) {
    T.push_back(test::lookingX({0.1 * k, 0, 1}));
    mapper.addImage(test::render(s, test::smallCamera(), T[k], k, 100 + k));
  }
  int hook_calls = 0;
  mapper.setFuseHook([&](TimeNs, const RgbdFrame& f) { hook_calls += f.depth.empty() ? 0 : 1; });
  // Not initialized: nothing happens, images wait.
  EXPECT_EQ(mapper.sync({}), 0u);
  EXPECT_EQ(mapper.bufferedImages(), 4u);
  // Window 100 (keyframe), 101 (not), 102 (newest, undecided).
  Window w = {{100, T[0], true}, {101, T[1], false}, {102, T[2], false}};
  EXPECT_EQ(mapper.sync(w), 1u);
  EXPECT_TRUE(mapper.map().isLive(100));
  EXPECT_EQ(hook_calls, 1);
  EXPECT_EQ(mapper.bufferedImages(), 2u);  // 102 (undecided) and 103 (not yet processed)
  // Re-optimization moves 100; 101 was dropped; 102 became a keyframe; 100 leaves.
  Pose moved = T[0];
  moved.p.y() += 0.05;
  w = {{100, moved, true}, {102, T[2], true}, {103, T[3], false}};
  EXPECT_EQ(mapper.sync(w), 1u);
  EXPECT_EQ(mapper.map().stats().moves, 1u);
  EXPECT_NEAR(mapper.keyframePoses().at(100).p.y(), 0.05, 1e-12);
  w = {{102, T[2], true}, {103, T[3], false}};
  mapper.sync(w);
  EXPECT_FALSE(mapper.map().isLive(100));
  EXPECT_TRUE(mapper.map().isLive(102));
  EXPECT_EQ(mapper.map().stats().keyframes, 2u);
  EXPECT_EQ(mapper.fuseMs().size(), 2u);
  EXPECT_GT(mapper.map().points().size(), 100u);
}

}  // namespace
}  // namespace gf
