// metrics.gnss.outage (scenarios/run/gnss_outage.cpp) and its two checks (checks.cpp).
#include <gtest/gtest.h>

#include "scenarios/run/checks.hpp"
#include "tests/scenarios/run/own_checks.hpp"
#include "scenarios/run/gnss_eval.hpp"

namespace gf {
namespace {

/// 1 Hz truth over [0, T): `n_low` satellites reach the antenna inside [a, b), 8 outside;
/// two more are blocked throughout (never counted).
sim::GnssTruthLog log1Hz(int T, double a, double b, int n_low) {
  sim::GnssTruthLog log;
  for (int t = 0; t < T; ++t) {
    sim::GnssEpochTruth e;
    e.t_ns = toNs(t);
    const int n = (t >= a && t < b) ? n_low : 8;
    for (int k = 0; k < n; ++k) {
      sim::GnssSatTruth s;
      s.prn = k + 1;
      s.tracked = true;
      s.path = k % 3 == 0 ? sim::SignalPath::NLOS : sim::SignalPath::LOS;  // NLOS still reaches
      e.sats.push_back(s);
    }
    for (int k = 0; k < 2; ++k) {
      sim::GnssSatTruth s;
      s.prn = 20 + k;
      s.path = sim::SignalPath::Blocked;
      e.sats.push_back(s);
    }
    log.epochs.push_back(e);
  }
  return log;
}

const OutageTruth kTruth{3, 0.0, 3.0};

Event ev(double t, const char* type) { return Event{toNs(t), type, {}}; }

GnssCheck bounds() {
  GnssCheck c;
  c.degraded_within_s = 2.0;
  c.recovered_within_s = 5.0;
  return c;
}

/// The outage checks by name: [0] degraded_within_s, [1] recovered_within_s, [2]
/// degraded_not_early, [3] recovered_not_early, [4] degraded_false_events.
std::vector<CheckResult> check(const OutageFigures& outage) {
  Checks cs;
  cs.gnss = bounds();
  RunMetrics m;
  m.gnss = GnssFigures{};
  m.gnss->outage = outage;
  const char* order[] = {"gnss.degraded_within_s", "gnss.recovered_within_s", "gnss.degraded_not_early",
                         "gnss.recovered_not_early", "gnss.degraded_false_events"};
  const auto all = test::ownChecks(cs, m);
  std::vector<CheckResult> out;
  for (const char* name : order)
    for (const auto& r : all)
      if (r.name == name) out.push_back(r);
  EXPECT_EQ(out.size(), 5u);
  return out;
}

TEST(GnssOutage, DelaysFromTheTruthEpochs) {
  const auto log = log1Hz(60, 20, 40, 1);  // outage epochs 20..39, back at 40
  const auto m = outageEventMetrics({ev(3, "gnss_recovered"), ev(21.5, "gnss_degraded"), ev(43, "gnss_recovered")},
                                    &log, kTruth);
  EXPECT_NEAR(m.toJson()["entry_delay_max_s"].get<double>(), 1.5, 1e-9);
  EXPECT_NEAR(m.toJson()["exit_delay_max_s"].get<double>(), 3.0, 1e-9);
  EXPECT_EQ(m.toJson()["counts"]["graded"], 1);
  EXPECT_EQ(m.toJson()["counts"]["degraded_outside_outages"], 0);
  const auto r = check(m);
  ASSERT_EQ(r.size(), 5u);
  for (const auto& c : r) EXPECT_TRUE(c.passed) << c.name << ": " << c.detail;
}

TEST(GnssOutage, EventsBeforeTheTruthEpochFail) {
  const auto log = log1Hz(60, 20, 40, 1);  // outage epochs 20..39, back at 40
  OutageTruth truth = kTruth;
  truth.early_tolerance_s = 1.0 / 15;
  // Degraded 0.05 s early (within a frame) passes; recovered 2 s early fails.
  auto r = check(outageEventMetrics({ev(19.95, "gnss_degraded"), ev(38, "gnss_recovered")}, &log, truth));
  EXPECT_TRUE(r[0].passed) << r[0].detail;
  EXPECT_TRUE(r[2].passed) << r[2].detail;
  EXPECT_TRUE(r[1].passed) << r[1].detail;  // -2 s <= 5 s: the upper bound alone would pass it
  EXPECT_FALSE(r[3].passed) << r[3].detail;
  // Degraded 3 s early: the upper bound passes, not-early fails.
  r = check(outageEventMetrics({ev(17, "gnss_degraded"), ev(41, "gnss_recovered")}, &log, truth));
  EXPECT_TRUE(r[0].passed) << r[0].detail;
  EXPECT_FALSE(r[2].passed) << r[2].detail;
}

TEST(GnssOutage, StrayDegradedEventsFail) {
  const auto log = log1Hz(60, 20, 40, 1);
  const auto r = check(outageEventMetrics(
      {ev(5, "gnss_degraded"), ev(6, "gnss_recovered"), ev(21, "gnss_degraded"), ev(42, "gnss_recovered")}, &log,
      kTruth));
  EXPECT_TRUE(r[0].passed) << r[0].detail;
  EXPECT_FALSE(r[4].passed) << r[4].detail;
  EXPECT_NE(r[4].detail.find("1 gnss_degraded events outside"), std::string::npos) << r[4].detail;
}

TEST(GnssOutage, LateOrMissingEventsFail) {
  const auto log = log1Hz(60, 20, 40, 3);  // 3 satellites: still an outage at max_sats 3
  auto r = check(outageEventMetrics({ev(23, "gnss_degraded"), ev(46, "gnss_recovered")}, &log, kTruth));
  EXPECT_FALSE(r[0].passed) << r[0].detail;  // 3 s > 2 s
  EXPECT_FALSE(r[1].passed) << r[1].detail;  // 6 s > 5 s
  r = check(outageEventMetrics({ev(45, "gnss_recovered")}, &log, kTruth));  // never degraded
  EXPECT_FALSE(r[0].passed);
  EXPECT_NE(r[0].detail.find("missed 1"), std::string::npos) << r[0].detail;
  r = check(outageEventMetrics({ev(21, "gnss_degraded")}, &log, kTruth));  // never recovered
  EXPECT_TRUE(r[0].passed);
  EXPECT_FALSE(r[1].passed) << r[1].detail;
  // With 4 satellites the same epochs are no outage: a scenario without one fails the check.
  const auto log4 = log1Hz(60, 20, 40, 4);
  r = check(outageEventMetrics({ev(21, "gnss_degraded")}, &log4, kTruth));
  EXPECT_FALSE(r[0].passed);
}

TEST(GnssOutage, OutageToTheRunEndLeavesRecoveryUnmeasured) {
  const auto log = log1Hz(30, 20, 40, 0);  // the run ends inside the outage
  const auto m = outageEventMetrics({ev(21, "gnss_degraded")}, &log, kTruth);
  EXPECT_EQ(m.toJson()["counts"]["open_at_run_end"], 1);
  const auto r = check(m);
  EXPECT_TRUE(r[0].passed);
  EXPECT_FALSE(r[1].passed);  // a recovery check that cannot be measured does not pass
  EXPECT_NE(r[1].detail.find("not measured"), std::string::npos) << r[1].detail;
}

TEST(GnssOutage, ShortDipsAreNotGradedAndStrayEventsCounted) {
  const auto log = log1Hz(60, 10, 12, 0);  // a 2 s dip
  const auto m = outageEventMetrics({ev(30, "gnss_degraded"), ev(31, "gnss_recovered")}, &log, kTruth);
  EXPECT_EQ(m.toJson()["counts"]["graded"], 0);
  EXPECT_EQ(m.toJson()["counts"]["shorter_than_min"], 1);
  EXPECT_EQ(m.toJson()["counts"]["degraded_outside_outages"], 1);
  EXPECT_TRUE(m.toJson()["entry_delay_max_s"].is_null());
}

TEST(GnssOutage, SatellitesBelowTheElevationBoundDoNotCount) {
  auto log = log1Hz(60, 20, 40, 1);
  for (auto& ep : log.epochs)
    for (std::size_t k = 0; k < ep.sats.size(); ++k) ep.sats[k].el_rad = k < 5 ? 0.1 : 0.5;  // 5.7 / 28.6 deg
  // At 10 deg only 3 of the 8 outside the outage count: one outage over the whole run.
  const auto m = outageEventMetrics({ev(1, "gnss_degraded")}, &log, OutageTruth{3, 10.0, 3.0});
  ASSERT_EQ(m.toJson()["outages"].size(), 1u);
  EXPECT_DOUBLE_EQ(m.toJson()["outages"][0]["start_s"].get<double>(), 0.0);
  EXPECT_EQ(m.toJson()["counts"]["open_at_run_end"], 1);
  // At 5 deg all count again: the outage is 20..39 s only.
  const auto m5 = outageEventMetrics({ev(21, "gnss_degraded")}, &log, OutageTruth{3, 5.0, 3.0});
  ASSERT_EQ(m5.toJson()["outages"].size(), 1u);
  EXPECT_DOUBLE_EQ(m5.toJson()["outages"][0]["start_s"].get<double>(), 20.0);
}

TEST(GnssOutage, NoTruthLogIsAnError) {
  const auto m = outageEventMetrics({}, nullptr, kTruth);
  EXPECT_FALSE(m.error.empty());
  const auto r = check(m);
  EXPECT_FALSE(r[0].passed);
  EXPECT_NE(r[0].detail.find("no GNSS truth log"), std::string::npos) << r[0].detail;
}

}  // namespace
}  // namespace gf
