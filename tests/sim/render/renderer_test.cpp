// Renderer: metric depth, projection consistency with intrinsics()/T_w_c(), segmentation ids,
// colour order and image orientation, on real EGL with a small inline model.
#include "sim/render/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace gf::sim {
namespace {

// Wall face at x = 2.0 m; two thin square markers facing -x; camera "front" 0.3 m high looking
// +x; camera "tilted" yawed, pitched and rolled. Off-screen buffer deliberately smaller than
// the 320x240 renders (the renderer must enlarge it).
constexpr char kXml[] = R"(
<mujoco>
  <statistic extent="2" center="0 0 0.5"/>
  <visual>
    <global offwidth="160" offheight="120"/>
    <map znear="0.005" zfar="10"/>
  </visual>
  <asset><material name="glow" emission="1" specular="0"/></asset>
  <worldbody>
    <light directional="true" dir="0 0 -1" castshadow="false"/>
    <body name="wall" pos="2.05 0 0.3">
      <geom type="box" size="0.05 1 0.5" rgba="0.5 0.5 0.5 1"/>
    </body>
    <body name="marker_a" pos="1.5 0.2 0.45">
      <geom type="box" size="0.001 0.02 0.02" rgba="1 0 0 1" material="glow"/>
    </body>
    <body name="marker_b" pos="1.2 -0.25 0.2">
      <geom type="box" size="0.001 0.015 0.015" rgba="0 0 1 1" material="glow"/>
    </body>
    <camera name="front" pos="0 0 0.3" xyaxes="0 -1 0 0 0 1" fovy="60"/>
    <camera name="tilted" pos="0.2 -0.3 0.5" xyaxes="0.5 -1.3 0.05 0.1 0.05 1" fovy="50"/>
  </worldbody>
</mujoco>)";

struct ModelDeleter { void operator()(mjModel* m) const { mj_deleteModel(m); } };
struct DataDeleter { void operator()(mjData* d) const { mj_deleteData(d); } };

class RendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char err[1000] = "";
    m_.reset(loadXmlString(kXml, err, sizeof(err)));
    ASSERT_TRUE(m_) << err;
    d_.reset(mj_makeData(m_.get()));
    mj_forward(m_.get(), d_.get());
  }
  static mjModel* loadXmlString(const char* xml, char* err, int errlen) {
    auto vfs = std::make_unique<mjVFS>();  // ~2 MB: keep it off the stack
    mj_defaultVFS(vfs.get());
    const int n = static_cast<int>(std::strlen(xml));
    mj_makeEmptyFileVFS(vfs.get(), "model.xml", n);
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "model.xml")], xml, n);
    mjModel* m = mj_loadXML("model.xml", vfs.get(), err, errlen);
    mj_deleteVFS(vfs.get());
    return m;
  }
  int cam(const char* name) const { return mj_name2id(m_.get(), mjOBJ_CAMERA, name); }
  int body(const char* name) const { return mj_name2id(m_.get(), mjOBJ_BODY, name); }

  std::unique_ptr<mjModel, ModelDeleter> m_;
  std::unique_ptr<mjData, DataDeleter> d_;
};

// Centroid (u, v) of the pixels labelled `id`; returns the pixel count.
int centroid(const cv::Mat& seg, int id, double& u, double& v) {
  double su = 0, sv = 0;
  int n = 0;
  for (int r = 0; r < seg.rows; ++r)
    for (int c = 0; c < seg.cols; ++c)
      if (seg.at<int>(r, c) == id) su += c, sv += r, ++n;
  if (n > 0) u = su / n, v = sv / n;
  return n;
}

TEST_F(RendererTest, OutputsHaveRequestedTypesAndSize) {
  Renderer r(m_.get(), 320, 240);
  cv::Mat rgb, depth, seg;
  r.render(m_.get(), d_.get(), cam("front"), rgb, depth, &seg);
  EXPECT_EQ(rgb.type(), CV_8UC3);
  EXPECT_EQ(depth.type(), CV_32FC1);
  EXPECT_EQ(seg.type(), CV_32SC1);
  EXPECT_EQ(rgb.size(), cv::Size(320, 240));
  EXPECT_EQ(depth.size(), cv::Size(320, 240));
  EXPECT_EQ(seg.size(), cv::Size(320, 240));
}

TEST_F(RendererTest, PlanarDepthOfWallIsExactToOneCentimetre) {
  Renderer r(m_.get(), 160, 120);
  cv::Mat rgb, depth, seg;
  r.render(m_.get(), d_.get(), cam("front"), rgb, depth, &seg);
  const int wall = body("wall");
  int checked = 0;
  for (int row = 0; row < 120; ++row)
    for (int col = 0; col < 160; ++col)
      if (seg.at<int>(row, col) == wall) {
        ASSERT_NEAR(depth.at<float>(row, col), 2.0, 0.01) << "pixel " << col << "," << row;
        ++checked;
      }
  EXPECT_GT(checked, 3000);  // the wall covers most of the middle of the image
  // The top rows look over the wall at nothing: depth reads the far plane (10 * extent 2).
  EXPECT_NEAR(depth.at<float>(2, 80), 20.0, 0.1);
}

TEST_F(RendererTest, MarkersProjectWithIntrinsicsWithinOnePixel) {
  const int W = 320, H = 240;
  Renderer r(m_.get(), W, H);
  cv::Mat rgb, depth, seg;
  for (const char* cam_name : {"front", "tilted"}) {
    const int c = cam(cam_name);
    r.render(m_.get(), d_.get(), c, rgb, depth, &seg);
    const CameraIntrinsics K = Renderer::intrinsics(m_.get(), c, W, H);
    const Pose T_c_w = Renderer::T_w_c(m_.get(), d_.get(), c).inverse();
    for (const char* marker : {"marker_a", "marker_b"}) {
      const int b = body(marker);
      const Eigen::Vector3d face_w = Eigen::Vector3d(d_->xpos[3 * b] - 0.001, d_->xpos[3 * b + 1],
                                                     d_->xpos[3 * b + 2]);
      const Eigen::Vector3d p_c = T_c_w * face_w;
      ASSERT_GT(p_c.z(), 0.5) << cam_name << " " << marker;
      const double u = K.fx * p_c.x() / p_c.z() + K.cx;
      const double v = K.fy * p_c.y() / p_c.z() + K.cy;
      double mu = -1, mv = -1;
      ASSERT_GT(centroid(seg, b, mu, mv), 10) << cam_name << " " << marker << " not visible";
      EXPECT_NEAR(mu, u, 1.0) << cam_name << " " << marker;
      EXPECT_NEAR(mv, v, 1.0) << cam_name << " " << marker;
      // Depth at the marker is its optical-axis distance.
      EXPECT_NEAR(depth.at<float>(static_cast<int>(std::lround(mv)), static_cast<int>(std::lround(mu))),
                  p_c.z(), 0.01);
    }
  }
}

TEST_F(RendererTest, ColourIsBgrAndImageIsUpright) {
  Renderer r(m_.get(), 320, 240);
  cv::Mat rgb, depth, seg;
  r.render(m_.get(), d_.get(), cam("front"), rgb, depth, &seg);
  double u = 0, v = 0;
  ASSERT_GT(centroid(seg, body("marker_a"), u, v), 10);
  const cv::Vec3b red = rgb.at<cv::Vec3b>(static_cast<int>(v), static_cast<int>(u));
  EXPECT_GT(red[2], 200);  // BGR: red is channel 2
  EXPECT_LT(red[0], 60);
  EXPECT_LT(red[1], 60);
  EXPECT_LT(v, 120);  // marker_a is above the camera (z 0.45 > 0.3): upper half of the image
  EXPECT_LT(u, 160);  // and at +y world = left of a camera looking +x
  ASSERT_GT(centroid(seg, body("marker_b"), u, v), 10);
  const cv::Vec3b blue = rgb.at<cv::Vec3b>(static_cast<int>(v), static_cast<int>(u));
  EXPECT_GT(blue[0], 200);
  EXPECT_LT(blue[2], 60);
  EXPECT_GT(v, 120);  // below the camera
  EXPECT_GT(u, 160);  // to the right
}

TEST_F(RendererTest, SegmentationGivesBodyIdsAndMinusOneForNothing) {
  Renderer r(m_.get(), 160, 120);
  cv::Mat rgb, depth, seg;
  r.render(m_.get(), d_.get(), cam("front"), rgb, depth, &seg);
  int n_wall = 0, n_a = 0, n_b = 0, n_none = 0, n_other = 0;
  for (int row = 0; row < seg.rows; ++row)
    for (int col = 0; col < seg.cols; ++col) {
      const int id = seg.at<int>(row, col);
      if (id == body("wall")) ++n_wall;
      else if (id == body("marker_a")) ++n_a;
      else if (id == body("marker_b")) ++n_b;
      else if (id == -1) ++n_none;
      else ++n_other;
    }
  EXPECT_GT(n_wall, 3000);
  EXPECT_GT(n_a, 5);
  EXPECT_GT(n_b, 5);
  EXPECT_GT(n_none, 1000);  // above and below the wall
  EXPECT_EQ(n_other, 0);
  EXPECT_EQ(seg.at<int>(2, 80), -1);
  // Where the segmentation says "nothing", depth is the far plane.
  EXPECT_GT(depth.at<float>(2, 80), 19.0f);
}

TEST_F(RendererTest, IntrinsicsFollowVerticalFov) {
  const CameraIntrinsics K = Renderer::intrinsics(m_.get(), cam("front"), 160, 120);
  EXPECT_NEAR(K.fy, 60.0 / std::tan(30.0 * 3.14159265358979323846 / 180.0), 1e-9);
  EXPECT_DOUBLE_EQ(K.fx, K.fy);
  EXPECT_DOUBLE_EQ(K.cx, 79.5);
  EXPECT_DOUBLE_EQ(K.cy, 59.5);
  EXPECT_EQ(K.width, 160);
  EXPECT_EQ(K.height, 120);
  EXPECT_EQ(K.distortion, "none");
  EXPECT_THROW(Renderer::intrinsics(m_.get(), 7, 160, 120), std::invalid_argument);
}

TEST_F(RendererTest, OpticalFrameLooksAlongCameraAxis) {
  const Pose T_w_c = Renderer::T_w_c(m_.get(), d_.get(), cam("front"));
  const Eigen::Matrix3d R = T_w_c.R();
  EXPECT_TRUE(R.col(2).isApprox(Eigen::Vector3d(1, 0, 0), 1e-9));   // z forward = +x world
  EXPECT_TRUE(R.col(0).isApprox(Eigen::Vector3d(0, -1, 0), 1e-9));  // x right = -y world
  EXPECT_TRUE(R.col(1).isApprox(Eigen::Vector3d(0, 0, -1), 1e-9));  // y down
  EXPECT_TRUE(T_w_c.p.isApprox(Eigen::Vector3d(0, 0, 0.3), 1e-12));
}

TEST_F(RendererTest, BadArgumentsThrow) {
  Renderer r(m_.get(), 64, 48);
  cv::Mat rgb, depth;
  EXPECT_THROW(r.render(m_.get(), d_.get(), -1, rgb, depth), std::invalid_argument);
  EXPECT_THROW(r.render(m_.get(), d_.get(), m_->ncam, rgb, depth), std::invalid_argument);
  EXPECT_THROW(r.render(m_.get(), nullptr, 0, rgb, depth), std::invalid_argument);
  EXPECT_THROW(Renderer(m_.get(), 0, 48), std::invalid_argument);
}

TEST_F(RendererTest, SeveralRenderersCoexistAndRecreate) {
  cv::Mat rgb1, depth1, rgb2, depth2;
  {
    Renderer a(m_.get(), 64, 48);
    {
      Renderer b(m_.get(), 64, 48);
      b.render(m_.get(), d_.get(), cam("front"), rgb2, depth2);
    }
    a.render(m_.get(), d_.get(), cam("front"), rgb1, depth1);  // still works after b is gone
  }
  EXPECT_EQ(cv::norm(rgb1, rgb2, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(depth1, depth2, cv::NORM_INF), 0.0);
  Renderer c(m_.get(), 64, 48);  // EGL re-initialised after the last one was terminated
  c.render(m_.get(), d_.get(), cam("front"), rgb1, depth1);
  EXPECT_EQ(cv::norm(rgb1, rgb2, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace gf::sim
