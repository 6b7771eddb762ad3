// Sensor outages (issue #13): dead reckoning, camera dropouts (short and long), IMU dropouts,
// and the inconsistency checks' options, on the synthetic scene (no simulator).
#include "estimator/backend/dead_reckoning.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "estimator/backend/estimator.hpp"
#include "synthetic_scene.hpp"

namespace gf {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(DeadReckoning, CircleClosesAndStraightLineIsExact) {
  DeadReckoning dr(Pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.1, 0, -0.1)));
  WheelSample s;
  s.v_mps = 0.5;
  dr.start(0, Pose(), s);
  for (int k = 1; k <= 100; ++k) {  // 4 s straight at 0.5 m/s
    s.t_ns = toNs(0.04 * k);
    dr.push(s, 0.0);
  }
  EXPECT_NEAR(dr.T_w_i().p.x(), 2.0, 1e-9);
  EXPECT_NEAR(dr.T_w_i().p.y(), 0.0, 1e-9);
  const double w = 0.25, period = 2 * kPi / w;  // a full circle of radius 2 m
  const Eigen::Vector3d p0 = dr.T_w_i().p;
  const TimeNs t0 = s.t_ns;
  for (int k = 1; k <= 1000; ++k) {
    s.t_ns = t0 + toNs(period * k / 1000.0);
    dr.push(s, w);
  }
  EXPECT_LT((dr.T_w_i().p - p0).norm(), 0.02);
  // the mid-point rule averages the 0 -> w rate step: half a step of yaw, pi/1000
  EXPECT_NEAR(std::abs(yawOf(dr.T_w_i().q)), 0.0, 4e-3);
}

TEST(DeadReckoning, GyroYawRateNeedsAFreshImu) {
  std::deque<ImuSample> imu(2);
  imu[0].t_ns = 0;
  imu[1].t_ns = toNs(0.005);
  imu[0].gyro = imu[1].gyro = Eigen::Vector3d(0, 0, 0.3);
  double w = 0;
  ASSERT_TRUE(wheelYawRateFromImu(imu, toNs(0.004), toNs(0.1), Eigen::Vector3d(0, 0, 0.1),
                                  Eigen::Quaterniond::Identity(), &w));
  EXPECT_NEAR(w, 0.2, 1e-12);
  EXPECT_FALSE(wheelYawRateFromImu(imu, toNs(0.5), toNs(0.1), Eigen::Vector3d::Zero(),
                                   Eigen::Quaterniond::Identity(), &w));
}

struct Outage {
  double cam_t0 = -1, cam_t1 = -1;  // no images in [t0, t1), s
  double imu_t0 = -1, imu_t1 = -1;  // no IMU samples in [t0, t1), s
};

struct RunResult {
  std::vector<Event> events;
  std::vector<std::pair<TimeNs, Pose>> traj;
  double max_gap_s = 0;  // longest interval without a pose after the first one, s
  double ate = 0;
};

int count(const RunResult& r, const std::string& type) {
  return static_cast<int>(std::count_if(r.events.begin(), r.events.end(),
                                        [&](const Event& e) { return e.type == type; }));
}

// The scene's feeding loop with sensor outages.
RunResult runWithOutage(const Outage& out, double duration_s) {
  test::SceneOptions so;
  so.duration_s = duration_s;
  test::Scene scene(so);
  EstimatorOptions o;
  o.max_solver_time_s = 10.0;  // deterministic
  Estimator est(o, scene.calib());
  RunResult r;
  const TimeNs end = toNs(duration_s), di = toNs(1.0 / 200), dw = toNs(1.0 / 25), dc = toNs(1.0 / 15);
  auto in = [](TimeNs t, double a, double b) { return toSec(t) >= a && toSec(t) < b; };
  for (TimeNs ti = 0, tw = 0, tc = toNs(0.02); ti <= end;) {
    const TimeNs t = std::min({ti, tw, tc});
    if (t == ti) {
      if (!in(ti, out.imu_t0, out.imu_t1)) est.feedImu(scene.imu(toSec(ti)));
      ti += di;
    } else if (t == tw) {
      est.feedWheel(scene.wheel(toSec(tw)));
      tw += dw;
    } else {
      const FrameFeatures ff = scene.features(toSec(tc));
      if (!in(tc, out.cam_t0, out.cam_t1)) est.feedFeatures(ff);
      tc += dc;
    }
    for (auto& e : est.drainEvents()) r.events.push_back(std::move(e));
  }
  r.traj = est.trajectory();
  for (std::size_t k = 1; k < r.traj.size(); ++k)
    r.max_gap_s = std::max(r.max_gap_s, toSec(r.traj[k].first - r.traj[k - 1].first));
  r.ate = test::ate(scene, r.traj);
  return r;
}

TEST(EstimatorOutage, ShortCameraGapKeepsPosesAndRejoins) {
  // The fault-survival matrix's 1 s dropout (once 2.3 m ATE): poses throughout, no reset.
  Outage out;
  out.cam_t0 = 4.0;
  out.cam_t1 = 5.0;
  const RunResult r = runWithOutage(out, 8.0);
  std::printf("1 s camera gap: ATE %.4f m, max pose gap %.3f s\n", r.ate, r.max_gap_s);
  EXPECT_EQ(count(r, "camera_lost"), 1);
  EXPECT_EQ(count(r, "camera_recovered"), 1);
  EXPECT_EQ(count(r, "reset"), 0);
  EXPECT_LT(r.max_gap_s, 0.075);  // no longer than a frame period: wheel-rate poses in the gap
  EXPECT_LT(r.ate, 0.1);
}

// The "reason" of the run's first reset event ("" when there is none).
std::string firstResetReason(const RunResult& r) {
  const auto it = std::find_if(r.events.begin(), r.events.end(), [](const Event& e) { return e.as<ev::Reset>(); });
  return it == r.events.end() ? std::string() : it->as<ev::Reset>()->reason;
}

TEST(EstimatorOutage, LongCameraGapResetsAndReinitializes) {
  Outage out;
  out.cam_t0 = 3.0;
  out.cam_t1 = 14.0;  // > camera_gap_reset_s
  const RunResult r = runWithOutage(out, 17.0);
  std::printf("11 s camera gap: ATE %.4f m, max pose gap %.3f s\n", r.ate, r.max_gap_s);
  EXPECT_EQ(count(r, "camera_lost"), 1);
  ASSERT_EQ(count(r, "reset"), 1);
  EXPECT_EQ(firstResetReason(r), "camera_gap");
  EXPECT_GE(count(r, "initialized"), 2);
  EXPECT_LT(r.max_gap_s, 0.075);
  EXPECT_LT(r.ate, 0.5);
}

TEST(EstimatorOutage, ImuGapResetsDeadReckonsAndReinitializes) {
  Outage out;
  out.imu_t0 = 4.0;
  out.imu_t1 = 5.5;
  const RunResult r = runWithOutage(out, 9.0);
  std::printf("1.5 s IMU gap: ATE %.4f m, max pose gap %.3f s\n", r.ate, r.max_gap_s);
  EXPECT_EQ(count(r, "imu_lost"), 1);
  EXPECT_EQ(count(r, "imu_recovered"), 1);
  ASSERT_EQ(count(r, "reset"), 1);
  EXPECT_EQ(firstResetReason(r), "imu_gap");
  EXPECT_GE(count(r, "initialized"), 2);
  EXPECT_LT(r.max_gap_s, 0.25);
  EXPECT_LT(r.ate, 0.3);
}

TEST(EstimatorOutage, OptionsValidated) {
  EstimatorOptions o;
  o.camera_lost_periods = 1.0;
  EXPECT_THROW(validate(o), std::invalid_argument);
  o = EstimatorOptions();
  o.imu_gap_max_s = 0;
  EXPECT_THROW(validate(o), std::invalid_argument);
  o = EstimatorOptions();
  o.fail_max_speed_mps = -1;
  EXPECT_THROW(validate(o), std::invalid_argument);
}

}  // namespace
}  // namespace gf
