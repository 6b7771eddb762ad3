// The textured office world: loads quickly, clip planes pinned, enough Shi-Tomasi corners for
// KLT along the route, the loop is free of obstacles; prints the render cost per frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "sim/render/renderer.hpp"

namespace gf::sim {
namespace {

struct ModelDeleter { void operator()(mjModel* m) const { mj_deleteModel(m); } };
struct DataDeleter { void operator()(mjData* d) const { mj_deleteData(d); } };

class OfficeWorld : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string path = std::string(GF_TEST_DATA_DIR) + "/assets/worlds/office.xml";
    char err[1000] = "";
    const auto t0 = std::chrono::steady_clock::now();
    model_ = mj_loadXML(path.c_str(), nullptr, err, sizeof(err));
    load_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_NE(model_, nullptr) << err;
  }
  static void TearDownTestSuite() {
    mj_deleteModel(model_);
    model_ = nullptr;
  }
  void SetUp() override {
    ASSERT_NE(model_, nullptr);
    cam_ = mj_name2id(model_, mjOBJ_CAMERA, "test_cam");
    ASSERT_GE(cam_, 0);
    data_.reset(mj_makeData(model_));
  }
  // Put test_cam at (x, y, 0.3 m), looking horizontally along yaw (rad, from +x).
  void placeCamera(double x, double y, double yaw) {
    mjtNum* p = model_->cam_pos + 3 * cam_;
    p[0] = x, p[1] = y, p[2] = 0.3;
    const double c = std::cos(yaw), s = std::sin(yaw);
    // Rows of R_w_cam: columns are the MuJoCo camera axes x (right), y (up), z (backward).
    const mjtNum R[9] = {s, 0, -c, -c, 0, -s, 0, 1, 0};
    mju_mat2Quat(model_->cam_quat + 4 * cam_, R);
    mj_forward(model_, data_.get());
  }
  static int corners(const cv::Mat& bgr) {
    cv::Mat grey;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    std::vector<cv::Point2f> pts;
    cv::goodFeaturesToTrack(grey, pts, 150, 0.01, 30);
    return static_cast<int>(pts.size());
  }

  static mjModel* model_;
  static double load_s_;
  int cam_ = -1;
  std::unique_ptr<mjData, DataDeleter> data_;
};
mjModel* OfficeWorld::model_ = nullptr;
double OfficeWorld::load_s_ = 0;

TEST_F(OfficeWorld, LoadsQuicklyWithPinnedClipPlanesAndBuffer) {
  EXPECT_LT(load_s_, 2.0);
  const double znear = model_->vis.map.znear * model_->stat.extent;
  const double zfar = model_->vis.map.zfar * model_->stat.extent;
  EXPECT_GE(znear, 0.01);
  EXPECT_LE(znear, 0.02);
  EXPECT_GE(zfar, 20.0);
  EXPECT_GE(model_->vis.global.offwidth, 640);
  EXPECT_GE(model_->vis.global.offheight, 480);
  EXPECT_EQ(model_->vis.quality.offsamples, 0);
  for (int i = 0; i < model_->nlight; ++i) EXPECT_EQ(model_->light_castshadow[i], 0);
  EXPECT_EQ(model_->nu, 0);  // no robot in the world file
  EXPECT_EQ(model_->njnt, 0);
}

TEST_F(OfficeWorld, EnoughCornersForKltAlongTheRoute) {
  Renderer r(model_, 640, 480);
  cv::Mat rgb, depth;
  // Start pose plus the middle of each leg of the 7 m x 5 m loop, looking along the route.
  const double poses[5][3] = {{0, 0, 0}, {0, -2.5, 0}, {3.5, 0, M_PI / 2},
                              {0, 2.5, M_PI}, {-3.5, 0, -M_PI / 2}};
  for (const auto& p : poses) {
    placeCamera(p[0], p[1], p[2]);
    r.render(model_, data_.get(), cam_, rgb, depth);
    EXPECT_GE(corners(rgb), 150) << "at " << p[0] << "," << p[1] << " yaw " << p[2];
    // Most of the view is within the depth camera's range (KLT features get depth).
    const double in_range = cv::countNonZero((depth > 0.3) & (depth < 6.0)) / (640.0 * 480.0);
    EXPECT_GT(in_range, 0.5) << "at " << p[0] << "," << p[1];
  }
}

// Horizontal rays at wheel, chassis and camera height along the loop and the start segment,
// on the centre line and 0.4 m to either side, hit nothing.
TEST_F(OfficeWorld, LoopAndStartSegmentAreFreeOfObstacles) {
  mj_forward(model_, data_.get());
  const double legs[5][4] = {{3.5, -2.5, 3.5, 2.5}, {3.5, 2.5, -3.5, 2.5},
                             {-3.5, 2.5, -3.5, -2.5}, {-3.5, -2.5, 3.5, -2.5},
                             {-4.3, 0, 4.3, 0}};
  for (const auto& l : legs) {
    const double dx = l[2] - l[0], dy = l[3] - l[1], len = std::hypot(dx, dy);
    const mjtNum dir[3] = {dx / len, dy / len, 0};
    for (double off : {-0.4, 0.0, 0.4})
      for (double z : {0.05, 0.3, 0.6}) {
        // Start 0.4 m before the leg's first corner so the corners are covered too.
        const mjtNum start[3] = {l[0] - 0.4 * dir[0] - off * dir[1], l[1] - 0.4 * dir[1] + off * dir[0], z};
        int geom = -1;
        const mjtNum dist = mj_ray(model_, data_.get(), start, dir, nullptr, 1, -1, &geom);
        EXPECT_TRUE(dist < 0 || dist > len + 0.8)
            << "leg from " << l[0] << "," << l[1] << " offset " << off << " z " << z
            << " hits geom " << geom << " at " << dist << " m";
      }
  }
}

// Informational: median render time of a 640x480 frame (RGB + depth, and with segmentation).
TEST_F(OfficeWorld, RenderCostPerFrame) {
  Renderer r(model_, 640, 480);
  cv::Mat rgb, depth, seg;
  std::vector<double> plain, with_seg;
  for (int i = 0; i < 50; ++i) {
    placeCamera(-3.0 + 0.12 * i, -2.5, 0.1 * std::sin(0.3 * i));
    auto t0 = std::chrono::steady_clock::now();
    r.render(model_, data_.get(), cam_, rgb, depth);
    auto t1 = std::chrono::steady_clock::now();
    r.render(model_, data_.get(), cam_, rgb, depth, &seg);
    auto t2 = std::chrono::steady_clock::now();
    plain.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    with_seg.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
  }
  std::nth_element(plain.begin(), plain.begin() + 25, plain.end());
  std::nth_element(with_seg.begin(), with_seg.begin() + 25, with_seg.end());
  std::printf("[ office  ] 640x480 render median: RGB+depth %.1f ms, +segmentation %.1f ms\n",
              plain[25], with_seg[25]);
  RecordProperty("rgbd_ms", std::to_string(plain[25]));
  RecordProperty("rgbd_seg_ms", std::to_string(with_seg[25]));
  EXPECT_LT(plain[25], 500.0);  // sanity only: timing depends on machine load
  EXPECT_GT(with_seg[25], 0.0);
}

}  // namespace
}  // namespace gf::sim
