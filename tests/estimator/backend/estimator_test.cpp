#include "estimator/backend/estimator.hpp"

#include <gtest/gtest.h>

#include "synthetic_scene.hpp"

namespace gf {
namespace {

EstimatorOptions testOptions() {
  EstimatorOptions o;
  o.max_solver_time_s = 10.0;  // never time-limited in tests: deterministic
  return o;
}

int countEvents(const std::vector<Event>& ev, const std::string& type) {
  return static_cast<int>(std::count_if(ev.begin(), ev.end(), [&](const Event& e) { return e.type == type; }));
}

TEST(Estimator, VisualInitAndAccurateTrajectory) {
  test::SceneOptions so;
  test::Scene scene(so);
  Estimator est(testOptions(), scene.calib());
  std::vector<Event> ev;
  scene.run(est, [&](double) { auto e = est.drainEvents(); ev.insert(ev.end(), e.begin(), e.end()); });
  ASSERT_TRUE(est.initialized());
  auto it = std::find_if(ev.begin(), ev.end(), [](const Event& e) { return e.type == "initialized"; });
  ASSERT_NE(it, ev.end());
  EXPECT_EQ(it->as<ev::Initialized>()->mode, "visual");
  EXPECT_EQ(countEvents(ev, "reset"), 0);
  const double e = test::ate(scene, est.trajectory());
  std::printf("ATE visual-init run: %.4f m over %zu poses\n", e, est.trajectory().size());
  EXPECT_LT(e, 0.05);
  std::vector<double> tot, sol, mar, bld;
  for (const auto& t : est.timings()) {
    tot.push_back(t.total_ms);
    sol.push_back(t.solve_ms);
    mar.push_back(t.marginalize_ms);
    bld.push_back(t.build_ms);
  }
  for (auto* v : {&tot, &sol, &mar, &bld}) std::sort(v->begin(), v->end());
  const std::size_t m = tot.size() / 2;
  std::printf("median per frame: total %.2f ms, solve %.2f, marginalize %.2f, build %.2f ms\n",
              tot[m], sol[m], mar[m], bld[m]);
}

TEST(Estimator, StationaryInitGravity) {
  test::SceneOptions so;
  so.still_s = 1.5;
  so.duration_s = 3.0;
  test::Scene scene(so);
  Estimator est(testOptions(), scene.calib());
  bool checked = false;
  scene.run(est, [&](double t) {
    for (const Event& e : est.drainEvents()) {
      if (e.type != "initialized" || checked) continue;
      EXPECT_EQ(e.as<ev::Initialized>()->mode, "stationary");
      EXPECT_LT(toSec(e.t_ns), 1.5);
      const Eigen::Vector3d z_est = est.newest().T_w_i().q.conjugate() * Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d z_gt = scene.T_w_i(t).q.conjugate() * Eigen::Vector3d::UnitZ();
      const double deg = std::acos(std::min(1.0, z_est.dot(z_gt))) * 180 / M_PI;
      std::printf("stationary init at %.2f s, gravity error %.3f deg\n", toSec(e.t_ns), deg);
      EXPECT_LT(deg, 0.5);
      checked = true;
    }
  });
  EXPECT_TRUE(checked);
}

TEST(Estimator, WheelHelpsWithVisualNoise) {
  test::SceneOptions so;
  so.pixel_noise = 1.5;
  so.duration_s = 10.0;
  double e[2];
  for (int k = 0; k < 2; ++k) {
    test::Scene scene(so);
    EstimatorOptions o = testOptions();
    o.use_wheel = k == 0;
    Estimator est(o, scene.calib());
    scene.run(est, [](double) {});
    e[k] = test::ate(scene, est.trajectory());
  }
  std::printf("ATE with wheel %.4f m, without %.4f m\n", e[0], e[1]);
  EXPECT_LE(e[0], e[1] * 1.02);
}

TEST(Estimator, WindowAndMemoryStayFlat) {
  test::SceneOptions so;
  so.duration_s = 12.0;
  test::Scene scene(so);
  Estimator est(testOptions(), scene.calib());
  std::size_t max_frames = 0, max_lm_early = 0, max_lm_late = 0, max_imu = 0;
  int frames = 0;
  bool full = false;
  scene.run(est, [&](double t) {
    const auto c = est.counts();
    full = full || (est.initialized() && c.frames == 10u);
    if (full) {
      EXPECT_EQ(c.frames, 10u);
      ++frames;
    }
    max_frames = std::max(max_frames, c.frames);
    (t < 6 ? max_lm_early : max_lm_late) = std::max(t < 6 ? max_lm_early : max_lm_late, c.observations);
    max_imu = std::max(max_imu, c.imu_buffer);
    est.drainEvents();
  });
  EXPECT_GT(frames, 150);
  EXPECT_LE(max_frames, 11u);
  EXPECT_LT(max_imu, 40u);  // ~13 samples between two images + interpolation ends
  EXPECT_LT(max_lm_late, max_lm_early * 3 / 2 + 10);
  std::printf("observations max early %zu late %zu\n", max_lm_early, max_lm_late);
}

TEST(Estimator, Deterministic) {
  test::SceneOptions so;
  so.duration_s = 5.0;
  std::vector<std::pair<TimeNs, Pose>> tr[2];
  for (int k = 0; k < 2; ++k) {
    test::Scene scene(so);
    Estimator est(testOptions(), scene.calib());
    scene.run(est, [](double) {});
    tr[k] = est.trajectory();
  }
  ASSERT_EQ(tr[0].size(), tr[1].size());
  ASSERT_GT(tr[0].size(), 20u);
  for (std::size_t i = 0; i < tr[0].size(); ++i) {
    EXPECT_EQ(tr[0][i].first, tr[1][i].first);
    EXPECT_EQ(tr[0][i].second.p, tr[1][i].second.p);
    EXPECT_EQ(tr[0][i].second.q.coeffs(), tr[1][i].second.q.coeffs());
  }
}

TEST(Estimator, ResetWhenFeaturesVanishWithoutWheel) {
  test::SceneOptions so;
  so.duration_s = 6.0;
  so.blackout_t0 = 3.0;
  so.blackout_t1 = 3.5;
  test::Scene scene(so);
  EstimatorOptions o = testOptions();
  o.use_wheel = false;
  Estimator est(o, scene.calib());
  std::vector<Event> ev;
  scene.run(est, [&](double) { auto e = est.drainEvents(); ev.insert(ev.end(), e.begin(), e.end()); });
  auto it = std::find_if(ev.begin(), ev.end(), [](const Event& e) { return e.type == "reset"; });
  ASSERT_NE(it, ev.end());
  EXPECT_EQ(it->as<ev::Reset>()->reason, "few_features");
  EXPECT_GE(toSec(it->t_ns), 3.0);
  EXPECT_GE(countEvents(ev, "initialized"), 2);  // re-initialised after the blackout
  EXPECT_TRUE(est.initialized());
}

}  // namespace
}  // namespace gf
