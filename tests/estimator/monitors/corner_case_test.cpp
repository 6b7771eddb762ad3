// Corner-case handling of the real estimator on the synthetic scene: ZUPT on a parked robot
// (also with spinning wheels), wheel-anomaly detection on slip, wheel-dynamic initialization in
// darkness, wheel+IMU continuation through a feature blackout, and noise tracks (track survival).
#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include "../backend/synthetic_scene.hpp"

namespace gf {
namespace {

EstimatorOptions testOptions() {
  EstimatorOptions o;
  o.max_solver_time_s = 10.0;  // deterministic
  return o;
}

struct RunResult {
  std::vector<Event> events;
  std::vector<std::pair<TimeNs, Pose>> online, traj;
  double ate = 0;
  bool initialized = false;
};

RunResult runScene(const test::SceneOptions& so, const EstimatorOptions& o) {
  test::Scene scene(so);
  Estimator est(o, scene.calib());
  RunResult r;
  scene.run(est, [&](double) {
    auto e = est.drainEvents();
    r.events.insert(r.events.end(), e.begin(), e.end());
  });
  r.online = est.onlineTrajectory();
  r.traj = est.trajectory();
  r.ate = test::ate(scene, r.traj);
  r.initialized = est.initialized();
  return r;
}

std::vector<Event> ofType(const std::vector<Event>& ev, const std::string& type) {
  std::vector<Event> out;
  for (const auto& e : ev)
    if (e.type == type) out.push_back(e);
  return out;
}

Eigen::Vector3d positionAt(const std::vector<std::pair<TimeNs, Pose>>& tr, double t) {
  auto it = std::lower_bound(tr.begin(), tr.end(), toNs(t),
                             [](const std::pair<TimeNs, Pose>& a, TimeNs b) { return a.first < b; });
  return it == tr.end() ? Eigen::Vector3d::Constant(1e9) : it->second.p;
}

test::SceneOptions parked() {
  test::SceneOptions so;
  so.duration_s = 11.0;
  so.stop_t0 = 5.0;
  so.stop_t1 = 9.0;
  // The mean parallax of pure tracking noise is ~1.77 sigma: the paper's 0.5 px visual vote
  // needs sigma <~ 0.25 px (KLT on a static rendered scene gives ~0).
  so.pixel_noise = 0.15;
  return so;
}

TEST(CornerCases, ZuptStartsAndEndsAroundAParkedInterval) {
  const RunResult r = runScene(parked(), testOptions());
  ASSERT_TRUE(r.initialized);
  const auto starts = ofType(r.events, "stationary_start"), ends = ofType(r.events, "stationary_end");
  ASSERT_GE(starts.size(), 1u);
  ASSERT_GE(ends.size(), 1u);
  const double drift = (positionAt(r.online, 8.8) - positionAt(r.online, 5.4)).norm();
  std::printf("ZUPT: %zu start(s), first at %.3f s (G %.2f); end at %.3f s; parked drift %.5f m; ATE %.4f m\n",
              starts.size(), toSec(starts[0].t_ns), starts[0].detail["glrt"].get<double>(),
              toSec(ends.back().t_ns), drift, r.ate);
  EXPECT_EQ(starts.size(), 1u);  // no flicker, no false stationary while driving
  EXPECT_GE(toSec(starts[0].t_ns), 4.9);
  EXPECT_LT(toSec(starts[0].t_ns), 5.5);
  EXPECT_GE(toSec(ends.back().t_ns), 9.0);
  EXPECT_LT(toSec(ends.back().t_ns), 9.4);
  EXPECT_LT(drift, 0.005);
  EXPECT_LT(r.ate, 0.05);
}

TEST(CornerCases, ParkedWithSpinningWheelsDoesNotDrift) {
  test::SceneOptions so = parked();
  so.wheel_fault_t0 = 6.0;  // suspended: wheels report 0.3 m/s, robot still
  so.wheel_fault_t1 = 8.5;
  so.wheel_fault_mps = 0.3;
  double drift[2];
  for (int k = 0; k < 2; ++k) {
    EstimatorOptions o = testOptions();
    o.use_zupt = k == 0;
    o.use_wheel_anomaly = false;  // isolate the ZUPT path
    const RunResult r = runScene(so, o);
    ASSERT_TRUE(r.initialized);
    drift[k] = (positionAt(r.online, 8.4) - positionAt(r.online, 5.6)).norm();
  }
  std::printf("spinning wheels while parked: drift with ZUPT %.5f m, without %.5f m\n", drift[0], drift[1]);
  EXPECT_LT(drift[0], 0.01);
  EXPECT_GT(drift[1], 2 * drift[0]);
}

TEST(CornerCases, WheelAnomalyFlagsSlipIntervals) {
  test::SceneOptions so;
  so.duration_s = 8.0;
  so.wheel_fault_t0 = 4.0;  // wheels slip: +0.3 m/s over 1 s while driving
  so.wheel_fault_t1 = 5.0;
  so.wheel_fault_mps = 0.3;
  EstimatorOptions o = testOptions();
  const RunResult on = runScene(so, o);
  o.use_wheel_anomaly = false;
  const RunResult off = runScene(so, o);
  int in = 0, out = 0;
  for (const Event& e : ofType(on.events, "wheel_anomaly")) {
    const double t = toSec(e.t_ns);
    (t >= 4.0 && t <= 5.1 ? in : out)++;
    EXPECT_GT(e.detail["value"].get<double>(), e.detail["threshold"].get<double>());
  }
  std::printf("wheel anomaly: %d flagged in the 15 slip intervals, %d outside; ATE %.4f m (off: %.4f m)\n",
              in, out, on.ate, off.ate);
  EXPECT_GE(in, 10);
  EXPECT_LE(out, 2);
  EXPECT_TRUE(ofType(off.events, "wheel_anomaly").empty());
  EXPECT_LT(on.ate, off.ate);
}

TEST(CornerCases, WheelDynamicInitInDarkness) {
  test::SceneOptions so;
  so.duration_s = 7.0;
  so.blackout_t0 = 0.0;  // no features for the first 3 s while driving
  so.blackout_t1 = 3.0;
  const RunResult r = runScene(so, testOptions());
  ASSERT_TRUE(r.initialized);
  const auto init = ofType(r.events, "initialized");
  ASSERT_FALSE(init.empty());
  std::printf("wheel-dynamic init at %.3f s (tilt %.3f deg, |g| %.3f); ATE %.4f m over %zu poses\n",
              toSec(init[0].t_ns), init[0].detail.value("tilt_deg", -1.0),
              init[0].detail.value("gravity_norm", -1.0), r.ate, r.traj.size());
  EXPECT_EQ(init[0].as<ev::Initialized>()->mode, "wheel_dynamic");
  EXPECT_LT(toSec(init[0].t_ns), 1.0);
  EXPECT_TRUE(ofType(r.events, "reset").empty());
  EXPECT_LT(r.ate, 0.1);
}

TEST(CornerCases, KeepsPosesThroughABlackoutWithWheel) {
  test::SceneOptions so;
  so.duration_s = 9.0;
  so.blackout_t0 = 4.0;
  so.blackout_t1 = 6.0;
  const RunResult r = runScene(so, testOptions());
  ASSERT_TRUE(r.initialized);
  const auto n_dark = std::count_if(r.online.begin(), r.online.end(), [](const auto& p) {
    return toSec(p.first) > 4.0 && toSec(p.first) < 6.0;
  });
  std::printf("blackout 4-6 s with wheel: %ld online poses inside, ATE %.4f m\n",
              static_cast<long>(n_dark), r.ate);
  EXPECT_TRUE(ofType(r.events, "reset").empty());
  EXPECT_GE(n_dark, 28);
  EXPECT_LT(r.ate, 0.1);
}

int sumField(const std::vector<Event>& ev, const char* field) {
  int n = 0;
  for (const Event& e : ofType(ev, "features")) n += e.detail[field].get<int>();
  return n;
}

TEST(CornerCases, ConsistencyCheckRejectsMovingFeatures) {
  test::SceneOptions so;
  so.duration_s = 6.0;
  so.n_dynamic = 200;  // a crowd walking at 1 m/s in front of the start (with 80 at 0.5 m/s the
  // Huber loss alone kept the ATE within 1e-6 m of the check's: no test of the check)
  so.dynamic_speed_mps = 1.0;
  EstimatorOptions o = testOptions();
  const RunResult on = runScene(so, o);
  o.use_consistency_check = false;
  const RunResult off = runScene(so, o);
  const RunResult clean = runScene(test::SceneOptions{}, testOptions());
  const int rej = sumField(on.events, "rejected_dynamic"), rej_clean = sumField(clean.events, "rejected_dynamic");
  const int checked_clean = sumField(clean.events, "checked");
  std::printf("consistency check: %d dynamic rejections with a crowd (ATE %.4f m, off %.4f m); "
              "clean scene %d of %d checks\n", rej, on.ate, off.ate, rej_clean, checked_clean);
  ASSERT_TRUE(on.initialized);
  EXPECT_GT(rej, 20);
  EXPECT_EQ(sumField(off.events, "rejected_dynamic"), 0);
  EXPECT_LE(rej_clean, checked_clean / 1000);
  EXPECT_LE(on.ate, off.ate);
  const auto f = ofType(on.events, "features");
  ASSERT_FALSE(f.empty());
  for (const char* k : {"tracked", "rejected_flowback", "rejected_ransac", "rejected_dynamic"})
    EXPECT_TRUE(f.back().detail.contains(k)) << k;
}

TEST(CornerCases, VerdictsSayWhichLandmarksEnteredTheSolve) {
  test::SceneOptions so;
  so.duration_s = 4.0;
  so.n_dynamic = 80;
  so.dynamic_speed_mps = 0.5;
  test::Scene scene(so);
  Estimator est(testOptions(), scene.calib());
  int in_solve = 0, removed = 0, frames = 0;
  scene.run(est, [&](double) {
    ++frames;
    for (const FeatureVerdict& v : est.lastConsistencyVerdicts()) {
      EXPECT_FALSE(v.dynamic && v.in_solve) << "landmark " << v.id << " removed, yet in the solve";
      in_solve += v.in_solve;
      removed += v.dynamic;
    }
  });
  std::printf("verdicts over %d frames: %d in a solve, %d removed\n", frames, in_solve, removed);
  ASSERT_TRUE(est.initialized());
  EXPECT_GT(in_solve, 100);
  EXPECT_GT(removed, 0);
}

// A textureless view (#7, wall2): tracks of image noise. The tracker's flow-back keeps half of
// them each frame; the survivors slide over the image.
TEST(CornerCases, NoiseTracksGiveWheelDynamicInitAndNoLandmarks) {
  test::SceneOptions so;
  so.duration_s = 9.0;
  so.junk_t0 = 0.0;  // noise from the start until 5 s, then a textured view
  so.junk_t1 = 5.0;
  EstimatorOptions o = testOptions();
  o.min_track_survival = 0.65;
  const RunResult r = runScene(so, o);
  ASSERT_TRUE(r.initialized);
  const auto init = ofType(r.events, "initialized");
  ASSERT_FALSE(init.empty());
  EXPECT_EQ(init[0].as<ev::Initialized>()->mode, "wheel_dynamic");
  EXPECT_EQ(init[0].detail["reason"], "unstable_tracks");
  EXPECT_NEAR(init[0].detail["track_survival"].get<double>(), 0.5, 1e-9);
  const auto start = ofType(r.events, "visual_unreliable_start"), end = ofType(r.events, "visual_unreliable_end");
  ASSERT_EQ(start.size(), 1u);
  ASSERT_EQ(end.size(), 1u);
  EXPECT_LT(toSec(start[0].t_ns), 1.0);
  EXPECT_GT(toSec(end[0].t_ns), 5.0);  // the window's mean needs a few clean frames
  EXPECT_LT(toSec(end[0].t_ns), 6.0);
  for (const Event& e : ofType(r.events, "solver")) {  // no landmark while unreliable
    const double t = toSec(e.t_ns);
    if (t > toSec(start[0].t_ns) && t < toSec(end[0].t_ns)) {
      EXPECT_EQ(e.as<ev::Solver>()->landmarks, 0) << t;
    }
  }
  EstimatorOptions o_off = testOptions();
  o_off.min_track_survival = 0;
  const RunResult off = runScene(so, o_off);
  const auto init_off = ofType(off.events, "initialized");
  ASSERT_FALSE(init_off.empty());
  std::printf("noise tracks 0-5 s: ATE %.4f m with the survival test (init %s), %.4f m without (init %s)\n",
              r.ate, init[0].as<ev::Initialized>()->mode.c_str(), off.ate,
              init_off[0].as<ev::Initialized>()->mode.c_str());
  EXPECT_EQ(init_off[0].as<ev::Initialized>()->mode, "visual");
  EXPECT_LT(r.ate, off.ate);
}

TEST(CornerCases, CleanTracksAreNeverUnreliable) {
  EstimatorOptions o = testOptions();
  o.min_track_survival = 0.65;
  const RunResult r = runScene(test::SceneOptions{}, o);
  EXPECT_TRUE(ofType(r.events, "visual_unreliable_start").empty());
  const auto init = ofType(r.events, "initialized");
  ASSERT_FALSE(init.empty());
  EXPECT_EQ(init[0].as<ev::Initialized>()->mode, "visual");
}

}  // namespace
}  // namespace gf
