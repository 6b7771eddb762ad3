#include "scenarios/run/checks.hpp"
#include "tests/scenarios/run/own_checks.hpp"

#include <map>

#include <gtest/gtest.h>

#include "scenarios/run/metrics.hpp"

namespace gf {
namespace {

TEST(Checks, UpperBoundsPassAndFail) {
  Checks c;
  c.accuracy.ate_rmse_max = 0.1;
  c.accuracy.drift_pct_max = 0.5;
  RunMetrics m = test::withAte(0.05);
  m.accuracy.drift_pct = 0.7;
  const auto r = test::ownChecks(c, m);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(r[0].passed);
  EXPECT_EQ(r[0].name, "accuracy.ate_rmse_m");
  EXPECT_FALSE(r[1].passed);
}

TEST(Checks, EnuRmseBoundWithoutGnssFusionFails) {
  Checks c;
  c.accuracy.enu_rmse_max = 1.0;
  const auto ok = test::ownChecks(c, test::withEnu(0.7));
  ASSERT_EQ(ok.size(), 1u);
  EXPECT_EQ(ok[0].name, "accuracy.enu_rmse_m");
  EXPECT_TRUE(ok[0].passed);
  EXPECT_FALSE(test::ownChecks(c, test::withEnu(1.2))[0].passed);
  EXPECT_FALSE(test::ownChecks(c, test::withEnu(std::nullopt))[0].passed);
  EXPECT_FALSE(test::ownChecks(c, RunMetrics{})[0].passed);  // no ENU trajectory at all
}

TEST(Checks, MissingValueFails) {
  Checks c;
  c.accuracy.ate_rmse_max = 0.1;
  c.init.time_max_s = 1.5;
  const auto r = test::ownChecks(c, test::withAte(std::nullopt));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_FALSE(r[0].passed);
  EXPECT_FALSE(r[1].passed);
}

TEST(Checks, InitModeMustMatch) {
  Checks c;
  c.init.mode = "visual";
  RunMetrics m;
  m.init.mode = "visual";
  EXPECT_TRUE(test::ownChecks(c, m)[0].passed);
  m.init.mode = "stationary";
  EXPECT_FALSE(test::ownChecks(c, m)[0].passed);
  m.init.mode.reset();
  EXPECT_FALSE(test::ownChecks(c, m)[0].passed);
}

TEST(Checks, MustBeatBaselineWithTolerance) {
  Checks c;
  c.baselines.must_beat = {"wheel_odometry", "eskf"};
  c.baselines.tolerance = 0.1;
  const BaselineTable base = {{"wheel_odometry", test::baseline(0.2)}};
  const auto r = test::ownChecks(c, test::withAte(0.21), base);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(r[0].passed);   // 0.21 <= 0.2 * 1.1
  EXPECT_NEAR(r[0].bound.get<double>(), 0.22, 1e-12);
  EXPECT_FALSE(r[1].passed);  // eskf was not run
  c.baselines.tolerance = -0.8;  // a margin: at most 0.2x the baseline ("5x worse without")
  const auto m = test::ownChecks(c, test::withAte(0.05), base);
  EXPECT_FALSE(m[0].passed);  // 0.05 > 0.2 * 0.2
  EXPECT_NEAR(m[0].bound.get<double>(), 0.04, 1e-12);
  EXPECT_TRUE(test::ownChecks(c, test::withAte(0.039), base)[0].passed);
}

TEST(Checks, CoverageIsAlwaysCheckedLast) {
  Checks c;
  c.accuracy.ate_rmse_max = 0.1;
  RunMetrics m = test::withAte(0.05);
  m.coverage = {1.5, 100, 90, 0.9};
  auto r = evaluateChecks(c, m, {});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[1].name, "coverage");
  EXPECT_FALSE(r[1].passed);  // 0.9 < 0.95 by default
  EXPECT_NE(r[1].detail.find("90 of 100 camera frames from 1.5 s"), std::string::npos) << r[1].detail;
  c.coverage_min = 0.9;
  EXPECT_TRUE(evaluateChecks(c, m, {})[1].passed);
  r = evaluateChecks(c, test::withAte(0.05), {});  // no coverage measured
  EXPECT_FALSE(r[1].passed);
}

TEST(Checks, IllPosedAlignmentIsSaidInTheAccuracyChecks) {
  Checks c;
  c.accuracy.ate_rmse_max = 0.5;
  RunMetrics m = test::withAte(0.2);
  m.accuracy.align = "se3";
  m.accuracy.ill_posed = true;
  m.accuracy.rotation_leverage_deg = 40.0;
  const auto r = test::ownChecks(c, m);
  EXPECT_TRUE(r[0].passed);
  EXPECT_NE(r[0].detail.find("ill-posed se3 alignment: a 40.0 deg rotation"), std::string::npos) << r[0].detail;
}

TEST(Checks, RegressionBoundFollowsTheNamedCheck) {
  Checks c;
  c.accuracy.ate_rmse_max = 0.14;  // the paper's bound
  c.regression = {{"accuracy.ate_rmse_m", 0.03, "10 seeds"}, {"accuracy.drift_pct", 1.0, "typo"}};
  const auto r = test::ownChecks(c, test::withAte(0.05));
  ASSERT_EQ(r.size(), 3u);
  EXPECT_TRUE(r[0].passed);   // within the paper's bound
  EXPECT_EQ(r[1].name, "accuracy.ate_rmse_m.regression");
  EXPECT_FALSE(r[1].passed);  // a regression against the measured spread
  EXPECT_NE(r[1].detail.find("10 seeds"), std::string::npos) << r[1].detail;
  EXPECT_FALSE(r[2].passed);  // names no check of the scenario: said, and fails
  EXPECT_NE(r[2].detail.find("no check named 'accuracy.drift_pct'"), std::string::npos) << r[2].detail;
  c.quick_run = true;  // a full-size figure does not bound the quick variant
  EXPECT_EQ(test::ownChecks(c, test::withAte(0.05)).size(), 1u);
}

TEST(Checks, EveryNumericCheckSaysWhichWayIsBetter) {
  Checks c;
  c.accuracy.ate_rmse_max = 0.1;
  c.init.mode = "visual";
  c.baselines.must_beat = {"wheel_odometry"};
  DetectionSpec d;
  d.truth = "wheel_invalid";
  d.event = "wheel_anomaly";
  d.recall_min = 0.9;
  d.false_events_per_min_max = 1.0;
  c.detections.push_back(d);
  RunMetrics m = test::withAte(0.05);
  m.detections[d.key()] = DetectionResult{};
  const auto r = test::ownChecks(c, m, {{"wheel_odometry", test::baseline(0.2)}});
  std::map<std::string, std::string> better;
  for (const auto& x : r) better[x.name] = x.toJson().value("better", "");
  EXPECT_EQ(better["accuracy.ate_rmse_m"], "lower");
  EXPECT_EQ(better["init.mode"], "");  // a word has no direction
  EXPECT_EQ(better["beats.wheel_odometry"], "lower");
  EXPECT_EQ(better["detect." + d.key() + ".recall"], "higher");
  EXPECT_EQ(better["detect." + d.key() + ".false_events_per_min"], "lower");
  EXPECT_EQ(evaluateChecks(c, m, {}).back().better, "higher");  // coverage
  // Not measured keeps the direction, so two versions still line up.
  RunMetrics real;
  real.accuracy.eval_error = real.accuracy.missing = "no ground truth";
  EXPECT_EQ(test::ownChecks(c, real)[0].better, "lower");
}

TEST(Checks, MissingReferenceIsNotMeasuredMissingOutputFails) {
  Checks c;
  c.accuracy.ate_rmse_max = 0.1;
  c.baselines.must_beat = {"wheel_odometry"};
  DetectionSpec d;
  d.truth = "wheel_invalid";
  d.event = "wheel_anomaly";
  d.recall_min = 0.9;
  c.detections.push_back(d);
  // A recording without ground truth, labels or baselines: nothing to grade against.
  RunMetrics real;
  real.accuracy.eval_error = real.accuracy.missing = "no ground truth";
  real.detections[d.key()].missing = "detection truth 'wheel_invalid' needs labels.csv";
  for (const auto& r : test::ownChecks(c, real)) {
    EXPECT_FALSE(r.measured) << r.name;
    EXPECT_FALSE(r.passed) << r.name;
    EXPECT_STREQ(r.status(), "not_measured");
    EXPECT_NE(r.detail.find("not measured: "), std::string::npos) << r.detail;
  }
  // The truth is there but the estimator gave nothing: that is measured, and fails.
  RunMetrics silent = test::withAte(std::nullopt);
  silent.detections[d.key()] = DetectionResult{};
  const auto r = test::ownChecks(c, silent, {{"wheel_odometry", test::baseline(0.2)}});
  ASSERT_EQ(r.size(), 3u);
  for (const auto& x : r) EXPECT_TRUE(x.measured) << x.name;
  for (const auto& x : r) EXPECT_FALSE(x.passed) << x.name;
  // A baseline that did not run: the comparison is not measured, the rest stands.
  const auto nob = test::ownChecks(c, test::withAte(0.05));
  EXPECT_TRUE(nob[0].passed);
  ASSERT_EQ(nob.size(), 3u);
  EXPECT_FALSE(nob[2].measured);
  EXPECT_NE(nob[2].detail.find("did not run"), std::string::npos) << nob[2].detail;
  EXPECT_EQ(nob[2].toJson()["status"], "not_measured");
}

TEST(Metrics, VisualRejoinIsTheFirstSolveWithLandmarksAfterTheLastWindow) {
  const auto solve = [](double t, int landmarks) { return Event::of(toNs(t), ev::Solver{3, 1.0, 1.0, 2.0, landmarks}); };
  const std::vector<Event> ev{solve(1.0, 30),  // before: ignored
                              solve(8.0, 0),   // still blind
                              solve(8.133, 12), solve(9.0, 40)};
  const auto m = visualRejoinMetrics(ev, {{0.0, 3.0}, {5.0, 8.0}});
  EXPECT_DOUBLE_EQ(m.fault_end_s.value(), 8.0);
  EXPECT_NEAR(m.delay_s.value(), 0.133, 1e-9);
  EXPECT_FALSE(visualRejoinMetrics(ev, {}).delay_s);
  const auto never = visualRejoinMetrics(ev, {{0.0, 9.5}});
  EXPECT_FALSE(never.delay_s);
  EXPECT_FALSE(never.reason.empty());

  Checks c;
  c.visual_rejoin.after = "occlusion";
  c.visual_rejoin.within_s = 1.0;
  RunMetrics run;
  run.visual_rejoin = m;
  EXPECT_TRUE(test::ownChecks(c, run)[0].passed);
  RunMetrics blind;
  blind.visual_rejoin = never;
  const auto r = test::ownChecks(c, blind);
  EXPECT_FALSE(r[0].passed);  // never rejoined: fails, saying why
  EXPECT_NE(r[0].detail.find("no solve"), std::string::npos) << r[0].detail;
  c.visual_rejoin.within_s = 0.1;
  EXPECT_FALSE(test::ownChecks(c, run)[0].passed);
  EXPECT_FALSE(test::ownChecks(c, RunMetrics{})[0].passed);  // not evaluated: fails
}

TEST(Metrics, PercentileInterpolates) {
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4, 5}, 50), 3);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 50), 2.5);
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 100), 4);
  EXPECT_TRUE(std::isnan(percentile({}, 50)));
}

TEST(Metrics, InitFromFirstInitializedEvent) {
  std::vector<Event> ev{{toNs(0.5), "keyframe"}, Event::of(toNs(1.25), ev::Initialized{"visual", 1.25}),
                        Event::of(toNs(9.0), ev::Initialized{"stationary", 0.5})};
  const auto m = initMetrics(ev);
  EXPECT_EQ(m.mode.value(), "visual");
  EXPECT_DOUBLE_EQ(m.time_s.value(), 1.25);
  EXPECT_FALSE(initMetrics({}).mode);
}

}  // namespace
}  // namespace gf

namespace gf {
namespace {

// A flat loop whose estimate sinks 1 cm per metre: the vertical drift is 1 % of the distance
// whichever alignment grades the run (se3 tilts the estimate, which must not hide it).
TEST(Metrics, VerticalDriftIsSeenThroughEveryAlignment) {
  std::vector<StampedPose> gt, est;
  double s = 0;
  Eigen::Vector2d p(0, 0);
  for (int k = 0; k <= 400; ++k) {
    const double yaw = 2.0 * M_PI * k / 400.0;  // a 4 m circle-ish loop of 25 m
    const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    gt.push_back({0.1 * k, Pose(q, Eigen::Vector3d(p.x(), p.y(), 0.0))});
    est.push_back({0.1 * k, Pose(q, Eigen::Vector3d(p.x(), p.y(), -0.01 * s))});
    const Eigen::Vector2d step(0.0625 * std::cos(yaw), 0.0625 * std::sin(yaw));
    p += step;
    s += step.norm();
  }
  for (const eval::AlignMode mode : {eval::AlignMode::POSYAW, eval::AlignMode::SE3}) {
    const AccuracyFigures m = accuracyMetrics(gt, est, mode);
    ASSERT_TRUE(m.drift_z_m && m.drift_z_pct) << eval::toString(mode);
    EXPECT_NEAR(*m.drift_z_m, -0.25, 0.01) << eval::toString(mode);
    EXPECT_NEAR(*m.drift_z_pct, 1.0, 0.05) << eval::toString(mode);
  }
  Checks c;
  c.accuracy.drift_z_pct_max = 0.2;
  RunMetrics rm;
  rm.accuracy = accuracyMetrics(gt, est, eval::AlignMode::SE3);
  const auto out = evaluateChecks(c, rm, {});
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.front().name, "accuracy.drift_z_pct");
  EXPECT_FALSE(out.front().passed);
}

}  // namespace
}  // namespace gf
