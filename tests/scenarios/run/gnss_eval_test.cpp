#include "scenarios/run/gnss_eval.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace gf {
namespace {

/// Straight line along +x: speed(t) m/s piecewise (integrated), samples every 50 ms over [0, T].
std::vector<StampedPose> lineTruth(double T, double (*speed)(double)) {
  std::vector<StampedPose> out;
  double x = 0;
  for (int k = 0; k * 0.05 <= T + 1e-9; ++k) {
    const double t = k * 0.05;
    if (k > 0) x += speed(t - 0.025) * 0.05;
    out.push_back({t, Pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(x, 0, 0))});
  }
  return out;
}

double stopGo(double t) { return (t >= 4.0 && t < 8.0) ? 0.1 : 1.0; }  // slow in [4, 8) s

Event epoch(double t, const std::string& gated, int pr_used) {
  return Event::of(toNs(t), ev::GnssEpoch{8, pr_used, gated, pr_used});
}

TEST(GnssEval, TruthSpeedIsCentralDifference) {
  const auto truth = lineTruth(10, stopGo);
  EXPECT_NEAR(truthHorizontalSpeed(truth, 2.0), 1.0, 1e-9);
  EXPECT_NEAR(truthHorizontalSpeed(truth, 6.0), 0.1, 1e-9);
  EXPECT_LT(truthHorizontalSpeed(truth, 11.0), 0.0);  // outside the truth
  Pose p;
  ASSERT_TRUE(truthPoseAt(truth, 1.025, p));
  EXPECT_NEAR(p.p.x(), 1.025, 1e-9);
}

TEST(GnssEval, LowSpeedShareCountsOnlyRunningEpochs) {
  const auto truth = lineTruth(10, stopGo);
  std::vector<Event> ev{epoch(1, "not_initialized", 0), epoch(3, "none", 6),
                        epoch(5, "lowspeed", 0), epoch(6, "lowspeed", 0), epoch(7, "none", 5),  // slow, one used
                        epoch(9, "lowspeed", 0),                                                 // fast, gated
                        Event::of(toNs(5.5), ev::GnssSatelliteRejected{"G", 3, "elevation", 5.0, 0.0})};
  const auto m = lowSpeedGatingMetrics(ev, truth, 0.3);
  EXPECT_NEAR(m.lowspeed_gated_share.value(), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.fast_gated_share.value(), 0.5, 1e-12);
  EXPECT_EQ(m.slow_epochs, 3);
  EXPECT_EQ(m.slow_with_pseudoranges_used, 1);
  EXPECT_EQ(m.epochs_total, 6);
  EXPECT_EQ(m.slow_epochs_before_init, 0);  // t = 1 s is fast
}

TEST(GnssEval, LowSpeedShareIsNullWithoutSlowEpochs) {
  const auto truth = lineTruth(3, stopGo);
  const auto m = lowSpeedGatingMetrics({epoch(1, "none", 6), epoch(2, "not_initialized", 0)}, truth, 0.3);
  EXPECT_FALSE(m.lowspeed_gated_share);
  EXPECT_EQ(m.fast_epochs, 1);
}

sim::GnssSatTruth sat(int prn, sim::SignalPath path, bool tracked = true) {
  sim::GnssSatTruth s;
  s.sys = GnssSystem::GPS;
  s.prn = prn;
  s.path = path;
  s.tracked = tracked;
  return s;
}

Event rejected(double t, const std::string& sys, int prn, const std::string& reason) {
  return Event::of(toNs(t), ev::GnssSatelliteRejected{sys, prn, reason, 30.0, 0.0});
}

TEST(GnssEval, NlosShareFromTruthAndRejections) {
  sim::GnssTruthLog log;
  for (double t : {1.0, 2.0, 3.0}) {
    sim::GnssEpochTruth e;
    e.t_ns = toNs(t);
    e.sats = {sat(1, sim::SignalPath::NLOS), sat(2, sim::SignalPath::NLOS), sat(3, sim::SignalPath::LOS),
              sat(4, sim::SignalPath::NLOS, false), sat(5, sim::SignalPath::Blocked, false)};
    log.epochs.push_back(e);
  }
  const std::vector<Event> ev{epoch(1, "none", 1), epoch(2, "none", 2), epoch(3, "lowspeed", 0),
                              rejected(1, "G", 1, "residual"), rejected(1, "G", 2, "elevation"),
                              rejected(1, "G", 3, "residual"), rejected(2, "G", 2, "residual"),
                              rejected(2, "E", 1, "residual"),  // another system's PRN 1
                              rejected(3, "G", 1, "residual")};
  const auto m = nlosRejectionMetrics(ev, &log);
  EXPECT_NEAR(m.nlos_rejected_share.value(), 3.0 / 4.0, 1e-12);  // t = 3 s skipped (lowspeed)
  EXPECT_NEAR(m.los_rejected_share.value(), 0.5, 1e-12);
  EXPECT_EQ(m.sat_epochs, 4);
  EXPECT_EQ(m.detail["rejected_by_reason"]["residual"], 2);
  EXPECT_EQ(m.detail["epochs_skipped"]["lowspeed"], 1);
}

TEST(GnssEval, NlosShareNullWithoutTruthLog) {
  const auto m = nlosRejectionMetrics({epoch(1, "none", 3)}, nullptr);
  EXPECT_FALSE(m.nlos_rejected_share);
  EXPECT_FALSE(m.error.empty());
}

TEST(GnssEval, DriftPlacesLocalByFirstPoseOnly) {
  const auto truth = lineTruth(20, [](double) { return 1.0; });
  // GNSS estimate: ENU, from t = 5 s, a constant 0.5 m north offset.
  std::vector<StampedPose> enu, local;
  for (double t = 5; t <= 20 + 1e-9; t += 1)
    enu.push_back({t, Pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(t, 0.5, 0))});
  // Local: its own frame rotated by 90 deg and shifted, with a 2 % scale drift along the path.
  const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  for (double t = 1; t <= 20 + 1e-9; t += 1)
    local.push_back({t, Pose(q.conjugate(), q.conjugate() * Eigen::Vector3d(1.02 * t - 0.02, 0, 0) +
                                                Eigen::Vector3d(7, 3, 0))});
  const auto m = enuDriftMetrics(truth, enu, {{"no_gnss", local}});
  EXPECT_NEAR(m.detail["span_s"][0].get<double>(), 5.0, 1e-9);
  EXPECT_NEAR(m.detail["distance_m"].get<double>(), 15.0, 1e-6);
  EXPECT_NEAR(m.detail["estimator"]["h_rmse_m"].get<double>(), 0.5, 1e-9);
  const auto& b = m.detail["baselines"]["no_gnss"];
  EXPECT_NEAR(b["h_final_m"].get<double>(), 0.02 * 19, 1e-6);  // 2 % of the 19 m from its first pose
  EXPECT_NEAR(m.estimator.value(), 100 * 0.5 / 15, 1e-9);
  EXPECT_LT(m.baselines.at("no_gnss").value(), m.estimator.value());  // short run: local wins
}

TEST(GnssEval, DriftWithoutEnuTrajectoryIsNull) {
  const auto truth = lineTruth(5, [](double) { return 1.0; });
  const auto m = enuDriftMetrics(truth, {}, {});
  EXPECT_FALSE(m.estimator);
  EXPECT_TRUE(m.detail.contains("error"));
}

TEST(GnssEval, GrowthPlacesEveryTrajectoryAtTheWindowStart) {
  const auto truth = lineTruth(30, [](double) { return 1.0; });
  // ENU estimate: 0.2 m north at t <= 10 s, then the offset grows by 0.05 m/s.
  std::vector<StampedPose> enu, local;
  for (double t = 0; t <= 30 + 1e-9; t += 1)
    enu.push_back({t, Pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(t, 0.2 + 0.05 * std::max(0.0, t - 10), 0))});
  // Local: rotated 90 deg and shifted, 3 % scale drift from its start (t = 0).
  const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  for (double t = 0; t <= 30 + 1e-9; t += 1)
    local.push_back({t, Pose(q.conjugate(), q.conjugate() * Eigen::Vector3d(1.03 * t, 0, 0) + Eigen::Vector3d(7, 3, 0))});
  const auto m = errorGrowthMetrics(truth, enu, {{"no_gnss", local}}, 10.0, 20.0);
  // The estimator is placed like the baseline: zero error at the start, 0.05 m/s over 10 s.
  EXPECT_NEAR(m.detail["estimator"]["h_error_start_m"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(m.estimator.value(), 0.5, 1e-9);
  EXPECT_NEAR(m.detail["estimator"]["as_is"]["h_error_start_m"].get<double>(), 0.2, 1e-9);
  EXPECT_NEAR(m.detail["estimator"]["as_is"]["h_error_end_m"].get<double>(), 0.7, 1e-9);
  const auto& b = m.detail["baselines"]["no_gnss"];
  EXPECT_NEAR(b["h_error_start_m"].get<double>(), 0.0, 1e-9);         // placed at 10 s
  EXPECT_NEAR(b["growth_m"].get<double>(), 0.03 * 10, 1e-6);          // 3 % of the 10 m driven
  const auto none = errorGrowthMetrics(truth, enu, {{"no_gnss", local}}, 40.0, 50.0);
  EXPECT_FALSE(none.estimator);
  EXPECT_FALSE(none.baselines.at("no_gnss"));
}

}  // namespace
}  // namespace gf
