#include "estimator/frontend/camera_model.hpp"

#include <random>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

namespace gf {
namespace {

CameraIntrinsics base() {
  CameraIntrinsics c;
  c.width = 640;
  c.height = 480;
  c.fx = 615.3;
  c.fy = 614.9;
  c.cx = 321.7;
  c.cy = 238.2;
  return c;
}

CameraIntrinsics radtan() {
  CameraIntrinsics c = base();
  c.distortion = "radtan";
  c.dist = {-0.28, 0.074, 1.2e-4, -3.1e-4, 0.02};
  return c;
}

CameraIntrinsics equidistant() {
  CameraIntrinsics c = base();
  c.fx = c.fy = 290.0;  // wide angle
  c.distortion = "equidistant";
  c.dist = {-0.013, 0.021, -0.012, 0.002};
  return c;
}

// unproject(project) over a pixel grid: project(unproject(uv)) == uv within 1e-6 px.
void expectPixelRoundTrip(const CameraModel& cam) {
  double worst = 0;
  for (int v = 0; v < cam.height(); v += 16)
    for (int u = 0; u < cam.width(); u += 16) {
      const Eigen::Vector2d uv(u + 0.25, v + 0.75);
      const Eigen::Vector3d xy1 = cam.unproject(uv);
      EXPECT_DOUBLE_EQ(xy1.z(), 1.0);
      worst = std::max(worst, (cam.project(2.5 * xy1) - uv).norm());
    }
  EXPECT_LT(worst, 1e-6);
}

// project vs OpenCV on random points in front of the camera.
void expectAgreesWithOpenCv(const CameraModel& cam, bool fisheye) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uxy(-0.6, 0.6), uz(0.5, 5.0);
  std::vector<cv::Point3d> pts;
  for (int i = 0; i < 200; ++i) {
    const double z = uz(rng);
    pts.emplace_back(uxy(rng) * z, uxy(rng) * z * 0.75, z);
  }
  const CameraIntrinsics& in = cam.intrinsics();
  const cv::Matx33d K(in.fx, 0, in.cx, 0, in.fy, in.cy, 0, 0, 1);
  std::vector<cv::Point2d> ref;
  if (fisheye)
    cv::fisheye::projectPoints(pts, ref, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, in.dist);
  else
    cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, in.dist, ref);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector2d uv = cam.project(Eigen::Vector3d(pts[i].x, pts[i].y, pts[i].z));
    EXPECT_NEAR(uv.x(), ref[i].x, 1e-6) << i;
    EXPECT_NEAR(uv.y(), ref[i].y, 1e-6) << i;
  }
}

TEST(CameraModel, PinholeRoundTripAndCentre) {
  const CameraModel cam(base());
  expectPixelRoundTrip(cam);
  const Eigen::Vector2d c = cam.project(Eigen::Vector3d(0, 0, 3));
  EXPECT_NEAR(c.x(), 321.7, 1e-12);
  EXPECT_NEAR(c.y(), 238.2, 1e-12);
  const Eigen::Vector3d xy1 = cam.unproject(Eigen::Vector2d(321.7 + 615.3, 238.2));
  EXPECT_NEAR(xy1.x(), 1.0, 1e-12);
  EXPECT_NEAR(xy1.y(), 0.0, 1e-12);
}

TEST(CameraModel, RadTanRoundTripAndOpenCv) {
  const CameraModel cam(radtan());
  expectPixelRoundTrip(cam);
  expectAgreesWithOpenCv(cam, false);
  CameraIntrinsics four = radtan();
  four.dist.resize(4);  // k3 omitted
  const CameraModel cam4(four);
  expectPixelRoundTrip(cam4);
  expectAgreesWithOpenCv(cam4, false);
  EXPECT_FALSE(::testing::Test::HasFailure());
}

TEST(CameraModel, EquidistantRoundTripAndOpenCv) {
  const CameraModel cam(equidistant());
  expectPixelRoundTrip(cam);
  expectAgreesWithOpenCv(cam, true);
  EXPECT_FALSE(::testing::Test::HasFailure());
}

TEST(CameraModel, UnprojectMatchesUndistortPoints) {
  const CameraModel cam(radtan());
  const CameraIntrinsics& in = cam.intrinsics();
  const cv::Matx33d K(in.fx, 0, in.cx, 0, in.fy, in.cy, 0, 0, 1);
  const std::vector<cv::Point2f> uv = {{10, 12}, {320, 240}, {600, 50}, {630, 470}};
  std::vector<cv::Point2f> ref;
  cv::undistortPoints(uv, ref, K, in.dist, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT, 200, 0));
  const std::vector<Eigen::Vector3d> xy1 = cam.unprojectAll(uv);
  ASSERT_EQ(xy1.size(), uv.size());
  for (std::size_t i = 0; i < uv.size(); ++i) {
    EXPECT_NEAR(xy1[i].x(), ref[i].x, 2e-5) << i;
    EXPECT_NEAR(xy1[i].y(), ref[i].y, 2e-5) << i;
  }
}

TEST(CameraModel, InImageAndBehindCamera) {
  const CameraModel cam(base());
  EXPECT_TRUE(cam.inImage(Eigen::Vector2d(0, 0)));
  EXPECT_TRUE(cam.inImage(Eigen::Vector2d(639, 479)));
  EXPECT_FALSE(cam.inImage(Eigen::Vector2d(639.5, 10)));
  EXPECT_FALSE(cam.inImage(cv::Point2f(0.5f, 10.f), 1.0));
  EXPECT_TRUE(cam.inImage(cv::Point2f(1.0f, 10.f), 1.0));
  EXPECT_FALSE(cam.inImage(cam.project(Eigen::Vector3d(0, 0, -1))));
  EXPECT_EQ(cam.fx(), 615.3);
  EXPECT_EQ(cam.width(), 640);
  EXPECT_EQ(cam.height(), 480);
}

TEST(CameraModel, RejectsBadIntrinsics) {
  CameraIntrinsics c = base();
  c.distortion = "fov";
  EXPECT_THROW(CameraModel{c}, std::invalid_argument);
  c = radtan();
  c.dist.resize(3);
  EXPECT_THROW(CameraModel{c}, std::invalid_argument);
  c = equidistant();
  c.dist.push_back(0.0);
  EXPECT_THROW(CameraModel{c}, std::invalid_argument);
  c = base();
  c.fx = 0;
  EXPECT_THROW(CameraModel{c}, std::invalid_argument);
}

}  // namespace
}  // namespace gf
