#include "scenarios/run/map_eval.hpp"

#include <gtest/gtest.h>

namespace gf {
namespace {

std::vector<SurfacePoint> floorReference(double size_m, double step_m) {
  std::vector<SurfacePoint> ref;
  for (double x = 0; x <= size_m; x += step_m)
    for (double y = 0; y <= size_m; y += step_m) {
      SurfacePoint s;
      s.p = Eigen::Vector3d(x, y, 0);
      s.n = Eigen::Vector3d::UnitZ();
      s.has_normal = true;
      ref.push_back(s);
    }
  return ref;
}

TEST(MapEval, AccuracyCompletenessAndGhosts) {
  const auto ref = floorReference(1.0, 0.01);
  std::vector<Eigen::Vector3d> map;
  for (double x = 0.005; x <= 1.0; x += 0.03)
    for (double y = 0.005; y <= 1.0; y += 0.03) map.emplace_back(x, y, 0.01);  // 1 cm above
  MapAccuracy a = evaluateMap(map, ref, {});
  EXPECT_NEAR(a.mean_m, 0.01, 1e-3);
  EXPECT_NEAR(a.median_m, 0.01, 1e-3);
  EXPECT_GT(a.completeness, 0.99);
  EXPECT_EQ(a.ghosts, 0u);
  // Half the map gone: about half the floor is still covered (the 5 cm reach adds a band).
  std::vector<Eigen::Vector3d> half;
  for (const auto& p : map)
    if (p.x() < 0.5) half.push_back(p);
  a = evaluateMap(half, ref, {});
  EXPECT_GT(a.completeness, 0.45);
  EXPECT_LT(a.completeness, 0.62);
  // A ghost 1 m above the floor next to a walker's path; a far outlier elsewhere is no ghost.
  map.emplace_back(0.5, 0.5, 1.0);
  map.emplace_back(3.0, 3.0, 1.0);
  a = evaluateMap(map, ref, {Eigen::Vector2d(0.6, 0.5)});
  EXPECT_EQ(a.ghosts, 1u);
  EXPECT_NEAR(a.outlier_share, 2.0 / map.size(), 1e-12);
  EXPECT_GT(a.mean_m, 0.01);  // the outliers count at the search radius
}

TEST(MapEval, MaskedPixelsBecomeUnknownDepthAndPeopleGhostsAreOffTheCleanMap) {
  RgbdFrame f;
  f.rgb = cv::Mat(20, 30, CV_8UC3, cv::Scalar(1, 2, 3));
  f.depth = cv::Mat(20, 30, CV_16UC1, cv::Scalar(2000));
  cv::Mat mask(20, 30, CV_8UC1, cv::Scalar(0));
  mask.at<std::uint8_t>(10, 10) = 255;
  const RgbdFrame m = maskedFrame(f, mask, 2);
  EXPECT_EQ(m.depth.at<std::uint16_t>(10, 10), 1);
  EXPECT_EQ(m.depth.at<std::uint16_t>(12, 8), 1);     // dilated 2 px
  EXPECT_EQ(m.depth.at<std::uint16_t>(13, 10), 2000);
  EXPECT_EQ(f.depth.at<std::uint16_t>(10, 10), 2000);  // the input is untouched
  EXPECT_THROW(maskedFrame(f, cv::Mat(5, 5, CV_8UC1, cv::Scalar(0))), std::invalid_argument);
  // The people-free map as reference: a point 1 m above it next to a walker is a ghost.
  std::vector<Eigen::Vector3d> clean, map;
  for (double x = 0; x < 1; x += 0.03) clean.emplace_back(x, 0, 0);
  map = clean;
  map.emplace_back(0.5, 0.0, 1.0);
  const MapAccuracy a = evaluateMap(map, pointsAsReference(clean), {Eigen::Vector2d(0.5, 0.2)});
  EXPECT_EQ(a.ghosts, 1u);
  EXPECT_NEAR(a.median_m, 0.0, 1e-9);
}

TEST(MapEval, DedupReferenceKeepsOnePerCell) {
  std::vector<SurfacePoint> ref(400);
  for (int k = 0; k < 400; ++k) ref[k].p = Eigen::Vector3d(0.0025 + 0.005 * (k % 20), 0.0025 + 0.005 * (k / 20), 0.001);
  EXPECT_EQ(dedupReference(ref, 0.01).size(), 100u);  // 2 x 2 samples per 1 cm cell
}

sim::SimConfig worldConfig(const std::string& world) {
  sim::SimConfig c;
  c.world_path = std::string(GF_TEST_DATA_DIR) + "/assets/worlds/" + world + ".xml";
  c.robot_path = std::string(GF_TEST_DATA_DIR) + "/assets/robot/robot.xml";
  return c;
}

TEST(TruthScene, RaysHitTheStaticFloorNotTheRobot) {
  const TruthScene scene(worldConfig("office"));
  CameraIntrinsics cam;
  cam.width = 64;
  cam.height = 48;
  cam.fx = cam.fy = 60;
  cam.cx = 31.5;
  cam.cy = 23.5;
  Eigen::Matrix3d R;  // looking straight down from 1 m above the robot's start (origin)
  R << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  std::vector<SurfacePoint> ref;
  scene.castView(Pose(Eigen::Quaterniond(R), Eigen::Vector3d(0, 0, 1)), cam, 4, 0, 0, 0.1, 10, ref);
  ASSERT_EQ(ref.size(), 16u * 12u);
  int normals = 0;
  for (const auto& s : ref) {
    EXPECT_LT(std::fabs(s.p.z()), 0.03);  // floor (or the visual rug on it), not the robot top
    if (s.has_normal) {
      ++normals;
      EXPECT_GT(std::fabs(s.n.z()), 0.99);
    }
  }
  EXPECT_GT(normals, 150);
  EXPECT_TRUE(scene.peoplePath(10, 0.5).empty());
}

TEST(TruthScene, HallWalkersPaths) {
  const TruthScene scene(worldConfig("hall"));
  const auto path = scene.peoplePath(10, 0.5);
  EXPECT_EQ(path.size(), 10u * 21u);  // 10 walkers x 21 samples
  for (const auto& p : path) {
    EXPECT_GT(p.x(), 0.0);
    EXPECT_LT(p.x(), 20.0);
  }
}

}  // namespace
}  // namespace gf
