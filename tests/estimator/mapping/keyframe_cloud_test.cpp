#include "estimator/mapping/keyframe_cloud.hpp"

#include <gtest/gtest.h>

#include "estimator/mapping/map_options.hpp"
#include "estimator/io/strict_yaml.hpp"
#include "synthetic_scene.hpp"

namespace gf {
namespace {

TEST(KeyframeCloud, DepthRangeFilter) {
  const CameraIntrinsics c = test::smallCamera();
  RgbdFrame f;
  f.rgb = cv::Mat(c.height, c.width, CV_8UC3, cv::Scalar(1, 2, 3));
  f.depth = cv::Mat(c.height, c.width, CV_16UC1, cv::Scalar(2000));
  f.depth(cv::Rect(0, 0, 40, c.height)).setTo(200);     // 0.2 m: too near
  f.depth(cv::Rect(120, 0, 40, c.height)).setTo(5000);  // 5 m: too far
  f.depth(cv::Rect(60, 0, 10, c.height)).setTo(0);      // invalid
  MapOptions o;
  o.pixel_stride = 1;
  o.edge_max_jump = 0;  // range only
  DepthFilterStats st;
  const auto pts = extractPoints(f, RayTable(CameraModel(c), 1), o, &st);
  EXPECT_EQ(st.sampled, 160u * 120u);
  EXPECT_EQ(st.out_of_range, 80u * 120u);
  EXPECT_EQ(st.no_depth, 10u * 120u);
  EXPECT_EQ(pts.size(), 70u * 120u);
  for (const auto& p : pts) {
    EXPECT_NEAR(p.p_c.z(), 2.0f, 1e-5f);
    EXPECT_EQ(p.rgb, Eigen::Vector3f(3, 2, 1));  // BGR in, RGB out
  }
}

TEST(KeyframeCloud, DepthEdgeFilterDropsBothSidesOfAStep) {
  const CameraIntrinsics c = test::smallCamera();
  RgbdFrame f;
  f.rgb = cv::Mat(c.height, c.width, CV_8UC3, cv::Scalar(0, 0, 0));
  f.depth = cv::Mat(c.height, c.width, CV_16UC1, cv::Scalar(1000));
  f.depth(cv::Rect(80, 0, 80, c.height)).setTo(3000);  // step at u = 80
  MapOptions o;
  o.pixel_stride = 2;
  DepthFilterStats st;
  const auto pts = extractPoints(f, RayTable(CameraModel(c), 2), o, &st);
  EXPECT_EQ(st.edges, 2u * 60u);  // columns u = 78 and 80, every second row
  for (const auto& p : pts) {
    const float u = c.fx * p.p_c.x() / p.p_c.z() + c.cx;
    EXPECT_TRUE(u < 77.5f || u > 80.5f) << u;
  }
  o.edge_max_jump = 0;
  EXPECT_EQ(extractPoints(f, RayTable(CameraModel(c), 2), o).size(), 80u * 60u);
}

TEST(KeyframeCloud, VoxelAverageMergesPixelsOfOneVoxel) {
  std::vector<CloudPoint> pts(4);
  for (int k = 0; k < 4; ++k) {
    pts[k].p_c = Eigen::Vector3f(0.01f * k, 0, 1);  // all in one 5 cm voxel
    pts[k].rgb = Eigen::Vector3f(10.f * k, 0, 0);
    pts[k].weight = 1;
  }
  pts.push_back(pts[0]);
  pts.back().p_c.x() = 0.5f;  // another voxel
  const auto out = voxelAverage(pts, Pose(), 0.05);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FLOAT_EQ(out[0].weight, 4);
  EXPECT_NEAR(out[0].p_c.x(), 0.015f, 1e-6f);
  EXPECT_NEAR(out[0].rgb.x(), 15.f, 1e-4f);
}

TEST(KeyframeCloud, SizeMismatchThrows) {
  RgbdFrame f;
  f.rgb = cv::Mat(10, 10, CV_8UC3);
  f.depth = cv::Mat(10, 10, CV_16UC1);
  EXPECT_THROW(extractPoints(f, RayTable(CameraModel(test::smallCamera()), 1), MapOptions()),
               std::invalid_argument);
}

TEST(MapOptions, StrictLoading) {
  const MapOptions o = loadMapOptions(YAML::Load("{enabled: true, voxel_size_m: 0.02, depth_max_m: 3.5}"), "t.yaml");
  EXPECT_TRUE(o.enabled);
  EXPECT_DOUBLE_EQ(o.voxel_size_m, 0.02);
  EXPECT_DOUBLE_EQ(o.depth_max_m, 3.5);
  EXPECT_THROW(loadMapOptions(YAML::Load("{voxel: 0.02}"), "t.yaml"), InputError);
  EXPECT_THROW(loadMapOptions(YAML::Load("{voxel_size_m: -1}"), "t.yaml"), InputError);
  EXPECT_THROW(loadMapOptions(YAML::Load("{depth_min_m: 2, depth_max_m: 1}"), "t.yaml"), InputError);
  EXPECT_FALSE(loadMapOptions(YAML::Node(), "t.yaml").enabled);
  const MapOptions g = loadMapOptions(YAML::Load("{free_cell_m: 0.2, transient_span_s: 0.3, transient_misses: 2}"), "t.yaml");
  EXPECT_DOUBLE_EQ(g.free_cell_m, 0.2);
  EXPECT_DOUBLE_EQ(g.transient_span_s, 0.3);
  EXPECT_EQ(g.transient_misses, 2);
  EXPECT_THROW(loadMapOptions(YAML::Load("{free_cell_m: -0.1}"), "t.yaml"), InputError);
  EXPECT_THROW(loadMapOptions(YAML::Load("{transient_misses: 0}"), "t.yaml"), InputError);
}

}  // namespace
}  // namespace gf
