// Fault worlds: wall.xml (plain corridor) and hall.xml (walking people): the hall's people cover
// many corners. (Their load-and-drive smoke test is in tests/sim/render/worlds_catalogue_test.cpp.)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "sim/faults/people.hpp"
#include "sim/render/renderer.hpp"
#include "sim/robot/diff_drive.hpp"
#include "sim/simulator.hpp"
#include "sim/world/fault_injector.hpp"
#include "sim/world/scene_loader.hpp"
#include "tests/sim/core/sim_test_util.hpp"

namespace gf::sim {
namespace {

// Shi-Tomasi corners (150, quality 0.01, min distance 8 px) of a frame.
std::vector<cv::Point2f> corners(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  std::vector<cv::Point2f> pts;
  cv::goodFeaturesToTrack(g, pts, 150, 0.01, 8);
  return pts;
}

struct SceneFixture {
  ModelPtr model;
  DataPtr data;
  explicit SceneFixture(const std::string& world) {
    model = loadScene(test::assetPath("worlds/" + world), test::assetPath("robot/robot.xml"));
    data.reset(mj_makeData(model.get()));
    DiffDriveRobot robot(model.get());
    robot.place(model.get(), data.get(), 0, 0, 0);
  }
};

TEST(Worlds, HallPeopleWalkAndCarryManyCorners) {
  SceneFixture s("hall.xml");
  const mjModel* m = s.model.get();
  PeopleMover people(m);
  ASSERT_GE(people.count(), 8);
  const std::vector<int> ids = people.bodyIds();
  Renderer r(m, 320, 240);
  const int cam = DiffDriveRobot(m).cameraId();
  std::vector<double> share;
  cv::Mat rgb, depth, seg;
  for (double t = 0.5; t <= 10.0; t += 0.5) {
    people.apply(s.data.get(), t);
    mj_forward(m, s.data.get());
    r.render(m, s.data.get(), cam, rgb, depth, &seg);
    const auto pts = corners(rgb);
    int on = 0;
    for (const auto& p : pts) {
      const int b = seg.at<int>(cvRound(p.y), cvRound(p.x));
      on += std::find(ids.begin(), ids.end(), b) != ids.end();
    }
    share.push_back(pts.empty() ? 0.0 : static_cast<double>(on) / pts.size());
  }
  std::vector<double> sorted = share;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  std::printf("hall: %d people; share of corners on people: min %.2f, median %.2f, max %.2f\n",
              people.count(), sorted.front(), median, sorted.back());
  EXPECT_GE(median, 0.2);
  // Walking: positions change over time at walking speed.
  people.apply(s.data.get(), 1.0);
  const double x0 = s.data->mocap_pos[0], y0 = s.data->mocap_pos[1];
  people.apply(s.data.get(), 1.5);
  const double step = std::hypot(s.data->mocap_pos[0] - x0, s.data->mocap_pos[1] - y0);
  EXPECT_GT(step, 0.4);
  EXPECT_LT(step, 0.8);
}

TEST(Worlds, WallHasFewCorners) {
  SceneFixture wall("wall.xml"), office("office.xml");
  auto strongCorners = [](SceneFixture& s, double threshold) {
    Renderer r(s.model.get(), 320, 240);
    mj_forward(s.model.get(), s.data.get());
    cv::Mat rgb, depth, g, e;
    r.render(s.model.get(), s.data.get(), DiffDriveRobot(s.model.get()).cameraId(), rgb, depth);
    cv::cvtColor(rgb, g, cv::COLOR_BGR2GRAY);
    cv::cornerMinEigenVal(g, e, 3, 3);
    return cv::countNonZero(e > threshold);
  };
  const int n_wall = strongCorners(wall, 1e-3), n_office = strongCorners(office, 1e-3);
  std::printf("corner pixels (min eigenvalue > 1e-3): wall %d, office %d\n", n_wall, n_office);
  EXPECT_LT(n_wall * 10, n_office);
}

}  // namespace
}  // namespace gf::sim

namespace gf::sim {
namespace {

// A people fault: the walkers are out only inside its window, parked under the floor otherwise.
TEST(Worlds, PeopleFaultWindowShowsWalkers) {
  SceneFixture s("hall.xml");
  const mjModel* m = s.model.get();
  PeopleMover people(m);
  FaultInjector with({{"people", 2.0, 4.0, {}}}), without({});
  EXPECT_TRUE(without.peopleVisible(1.0));
  Renderer r(m, 160, 120);
  const int cam = DiffDriveRobot(m).cameraId();
  const std::vector<int> ids = people.bodyIds();
  auto personPixels = [&](double t) {
    people.apply(s.data.get(), t, with.peopleVisible(t));
    mj_forward(m, s.data.get());
    cv::Mat rgb, depth, seg;
    r.render(m, s.data.get(), cam, rgb, depth, &seg);
    int n = 0;
    for (int id : ids) n += cv::countNonZero(seg == id);
    return n;
  };
  const int before = personPixels(1.5), during = personPixels(3.0), after = personPixels(4.5);
  std::printf("people fault: person pixels %d before, %d during, %d after\n", before, during,
              after);
  EXPECT_EQ(before, 0);
  EXPECT_GT(during, 500);
  EXPECT_EQ(after, 0);
}

}  // namespace
}  // namespace gf::sim
