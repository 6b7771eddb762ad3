// Simulated GNSS receiver: measurement model against independent recomputation with the
// estimator's GNSS library, sky blockage/NLOS, determinism, SPP consistency, nominal sky.
#include <cmath>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "estimator/gnss/geodesy.hpp"
#include "estimator/gnss/nominal_constellation.hpp"
#include "estimator/gnss/rinex_obs.hpp"
#include "estimator/gnss/sat_position.hpp"
#include "estimator/gnss/spp.hpp"
#include "tests/sim/gnss/gnss_test_util.hpp"

namespace gf::sim {
namespace {

using test::elkoNav;
using test::kElkoNoonGps;
using test::noiseFreeGnss;

GnssReceiver makeReceiver(const GnssSimConfig& base, std::uint64_t seed = 5) {
  GnssSimConfig g = base;
  g.start_gps_s = kElkoNoonGps;
  return GnssReceiver(g, elkoNav(), seed);
}

TEST(GnssReceiver, PseudorangeIsGeometryPlusModelledTerms) {
  GnssSimConfig g = noiseFreeGnss();
  GnssReceiver rx = makeReceiver(g);
  GnssEpochTruth tr;
  const GnssEpoch e = rx.observe(0, Eigen::Vector3d(1, 2, 0.5), Eigen::Vector3d::Zero(), {}, &tr);
  ASSERT_GE(e.obs.size(), 12u);
  EXPECT_DOUBLE_EQ(e.gps_time_s, kElkoNoonGps);
  for (const GnssObservation& o : e.obs) {
    const GnssSatTruth* st = nullptr;
    for (const auto& s : tr.sats)
      if (s.sys == o.sys && s.prn == o.prn) st = &s;
    ASSERT_NE(st, nullptr);
    EXPECT_GT(st->tropo_m, 2.0);
    EXPECT_GT(st->iono_m, 0.5);
    EXPECT_NEAR(o.pseudorange_m, st->geometric_range_m + tr.clock_bias_m - st->sat_clock_m +
                                     st->iono_m + st->tropo_m, 1e-6);
    // Independent geometry: the estimator's transmit-time solution for this pseudorange.
    const gnss::TransmitSat tx =
        gnss::satelliteAtTransmit(elkoNav(), o.sys, o.prn, e.gps_time_s, o.pseudorange_m);
    ASSERT_TRUE(tx.ok);
    const double tau = e.gps_time_s - tr.clock_bias_m / gnss::kSpeedOfLight - tx.t_tx_gps_s;  // flight
    const Eigen::Vector3d sat = gnss::earthRotation(tx.state.pos_ecef_m, tau);
    EXPECT_NEAR((sat - tr.pos_ecef_m).norm(), st->geometric_range_m, 0.05);
    EXPECT_NEAR(gnss::kSpeedOfLight * tx.clock_l1_s, st->sat_clock_m, 0.05);
    EXPECT_EQ(o.lock_count, 1);
    EXPECT_NEAR(o.frequency_hz, gnss::signalFrequencyHz(o.sys), 0.0);
  }
}

TEST(GnssReceiver, NoiseFreeSppRecoversTheAntenna) {
  GnssReceiver rx = makeReceiver(noiseFreeGnss());
  const Eigen::Vector3d p_w(10, -5, 0.5), v_w(1.0, 0.5, 0);
  GnssEpochTruth tr;
  const GnssEpoch e = rx.observe(0, p_w, v_w, {}, &tr);
  gnss::SppOptions opt;
  opt.elevation_mask_deg = 10;
  const gnss::SppResult r = gnss::solveSpp(e, elkoNav(), opt);
  ASSERT_TRUE(r.valid) << r.status;
  EXPECT_LT((r.pos_ecef_m - tr.pos_ecef_m).norm(), 0.01);
  EXPECT_NEAR(r.clock_bias_m.at(GnssSystem::GPS), tr.clock_bias_m, 0.01);
  ASSERT_TRUE(r.vel_valid);
  EXPECT_LT((r.vel_ecef_mps - tr.vel_ecef_mps).norm(), 0.01);
  EXPECT_NEAR(r.clock_drift_mps, tr.clock_drift_mps, 0.01);
  const Eigen::Vector3d enu = gnss::ecefToEnu(r.pos_ecef_m, rx.originEcef());
  EXPECT_LT((enu - p_w).norm(), 0.02);  // world = ENU about the origin
}

TEST(GnssReceiver, BlockedSatellitesAreMissingAndNlosIsDelayedAndWeaker) {
  const GnssSimConfig g = noiseFreeGnss();
  GnssReceiver open = makeReceiver(g), blocked = makeReceiver(g), nlos = makeReceiver(g);
  const Eigen::Vector3d p(0, 0, 0.5), v = Eigen::Vector3d::Zero();
  const GnssEpoch eo = open.observe(0, p, v, {});
  // Everything north of the antenna is blocked (a building to the north).
  SkyFn north_wall = [](const Eigen::Vector3d& d) {
    return d.y() > 0 ? SkyRay{SignalPath::Blocked, 0} : SkyRay{};
  };
  GnssEpochTruth tb;
  const GnssEpoch eb = blocked.observe(0, p, v, north_wall, &tb);
  EXPECT_LT(eb.obs.size(), eo.obs.size());
  for (const auto& s : tb.sats) {
    const bool north = std::cos(s.az_rad) > 0;
    EXPECT_EQ(s.path == SignalPath::Blocked, north);
    EXPECT_EQ(s.tracked, !north);
  }
  SkyFn canopy = [](const Eigen::Vector3d&) { return SkyRay{SignalPath::NLOS, 1}; };
  GnssEpochTruth tn;
  const GnssEpoch en = nlos.observe(0, p, v, canopy, &tn);
  ASSERT_EQ(en.obs.size(), eo.obs.size());
  for (std::size_t k = 0; k < en.obs.size(); ++k) {
    EXPECT_GE(en.obs[k].pseudorange_m - eo.obs[k].pseudorange_m, g.nlos_delay_min_m - 1e-9);
    EXPECT_NEAR(en.obs[k].cn0_dbhz, eo.obs[k].cn0_dbhz - g.nlos_attenuation_db, 0.25);
    EXPECT_GT(tn.sats[0].extra_delay_m, 0.0);
  }
}

TEST(GnssReceiver, DeterministicForASeedAndDifferentForAnother) {
  const GnssSimConfig g;  // default noise
  GnssReceiver a = makeReceiver(g, 9), b = makeReceiver(g, 9), c = makeReceiver(g, 10);
  const Eigen::Vector3d p(0, 0, 0.5), v(0.5, 0, 0);
  for (int k = 0; k < 3; ++k) {
    const GnssEpoch ea = a.observe(k * 1000000000LL, p, v, {});
    const GnssEpoch eb = b.observe(k * 1000000000LL, p, v, {});
    const GnssEpoch ec = c.observe(k * 1000000000LL, p, v, {});
    ASSERT_EQ(ea.obs.size(), eb.obs.size());
    for (std::size_t i = 0; i < ea.obs.size(); ++i) {
      EXPECT_EQ(ea.obs[i].pseudorange_m, eb.obs[i].pseudorange_m);
      EXPECT_EQ(ea.obs[i].doppler_hz, eb.obs[i].doppler_hz);
      EXPECT_EQ(ea.obs[i].cn0_dbhz, eb.obs[i].cn0_dbhz);
      EXPECT_EQ(ea.obs[i].lock_count, k + 1);
    }
    ASSERT_FALSE(ec.obs.empty());
    EXPECT_NE(ea.obs[0].pseudorange_m, ec.obs[0].pseudorange_m);
  }
}

TEST(GnssReceiver, DopplerIsMinusTheRangeRateOverLambda) {
  GnssReceiver rx = makeReceiver(noiseFreeGnss());
  const Eigen::Vector3d v(1.5, -0.5, 0);
  std::vector<GnssEpoch> e;
  e.reserve(3);
  for (int k = 0; k < 3; ++k) e.push_back(rx.observe(k * 1000000000LL, v * k, v, {}));
  for (const auto& o : e[1].obs) {
    double p0 = 0, p2 = 0;
    for (const auto& x : e[0].obs) if (x.sys == o.sys && x.prn == o.prn) p0 = x.pseudorange_m;
    for (const auto& x : e[2].obs) if (x.sys == o.sys && x.prn == o.prn) p2 = x.pseudorange_m;
    if (p0 == 0 || p2 == 0) continue;
    const double lambda = 299792458.0 / o.frequency_hz;
    EXPECT_NEAR(o.doppler_hz, -(p2 - p0) / 2.0 / lambda, 0.05) << o.prn;
  }
}

TEST(GnssReceiver, NoiseGrowsTowardsTheHorizon) {
  GnssSimConfig g;
  GnssReceiver rx = makeReceiver(g);
  GnssEpochTruth tr;
  const GnssEpoch e = rx.observe(0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), {}, &tr);
  double lo_std = 0, hi_std = 1e9, lo_cn0 = 99, hi_cn0 = 0;
  for (const auto& o : e.obs)
    for (const auto& s : tr.sats) {
      if (s.sys != o.sys || s.prn != o.prn) continue;
      if (s.el_rad < 20 * M_PI / 180) { lo_std = std::max(lo_std, o.pr_std_m); lo_cn0 = std::min(lo_cn0, o.cn0_dbhz); }
      if (s.el_rad > 60 * M_PI / 180) { hi_std = std::min(hi_std, o.pr_std_m); hi_cn0 = std::max(hi_cn0, o.cn0_dbhz); }
    }
  ASSERT_GT(lo_std, 0.0);
  ASSERT_LT(hi_std, 1e9);
  EXPECT_GT(lo_std, 2.0 * hi_std);
  EXPECT_LT(lo_cn0, hi_cn0 - 5.0);
}

// Code multipath: lag-1 correlation and std of multipath_m / (sigma0 / sin el) over the
// satellites tracked at every epoch, for an antenna moving at `speed` (1 Hz epochs).
struct MultipathStats {
  double corr = 0, std = 0;
};
MultipathStats multipathStats(double speed) {
  GnssSimConfig g = noiseFreeGnss();
  g.multipath_sigma0_m = 0.4;
  GnssReceiver rx = makeReceiver(g, 3);
  std::map<int, std::vector<double>> unit;  // per GPS PRN
  for (int k = 0; k < 120; ++k) {
    GnssEpochTruth tr;
    const Eigen::Vector3d v(speed, 0, 0);
    rx.observe(k * 1000000000LL, v * k, v, {}, &tr);
    for (const auto& s : tr.sats)
      if (s.tracked) unit[s.sys == GnssSystem::GPS ? s.prn : 100 * static_cast<int>(s.sys) + s.prn]
                         .push_back(s.multipath_m / (0.4 / std::sin(s.el_rad)));
  }
  double sxy = 0, sxx = 0;
  int n = 0;
  for (const auto& [id, u] : unit) {
    if (u.size() < 120) continue;  // tracked throughout
    for (std::size_t k = 1; k < u.size(); ++k) sxy += u[k] * u[k - 1];
    for (double x : u) sxx += x * x;
    n += static_cast<int>(u.size());
  }
  EXPECT_GT(n, 1000);
  return {sxy / sxx, std::sqrt(sxx / n)};
}

TEST(GnssReceiver, MultipathIsABiasStandingStillAndNearlyWhiteWhenMoving) {
  const MultipathStats parked = multipathStats(0.0), driving = multipathStats(2.0);
  EXPECT_GT(parked.corr, 0.95);   // exp(-1 s / 60 s) = 0.98
  EXPECT_LT(driving.corr, 0.15);  // exp(-2 m / 0.5 m - 1/60) = 0.018
  EXPECT_NEAR(driving.std, 1.0, 0.1);  // std sigma0 / sin(el); parked: too few independent draws
  // and it is in the pseudorange: off, the same receiver gives the noise-free range
  GnssSimConfig g = noiseFreeGnss();
  GnssReceiver off = makeReceiver(g, 3);
  g.multipath_sigma0_m = 0.4;
  GnssReceiver on = makeReceiver(g, 3);
  GnssEpochTruth tr;
  const GnssEpoch e_off = off.observe(0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), {});
  const GnssEpoch e_on = on.observe(0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), {}, &tr);
  ASSERT_EQ(e_off.obs.size(), e_on.obs.size());
  for (std::size_t k = 0; k < e_on.obs.size(); ++k) {
    for (const auto& s : tr.sats) {
      if (s.sys != e_on.obs[k].sys || s.prn != e_on.obs[k].prn) continue;
      EXPECT_NE(s.multipath_m, 0.0);
      EXPECT_NEAR(e_on.obs[k].pseudorange_m - e_off.obs[k].pseudorange_m, s.multipath_m, 1e-6);
    }
  }
}

TEST(NominalConstellation, GivesAFullSkyOnAnyDate) {
  gnss::NominalConstellationOptions o;
  o.start_gps_s = 1.5e9;  // 2027
  o.span_s = 4 * 3600;
  const gnss::NavData nav = gnss::nominalConstellation(o);
  GnssSimConfig g = noiseFreeGnss();
  g.start_gps_s = 1.5e9 + 3600;
  GnssReceiver rx(g, nav, 1);
  GnssEpochTruth tr;
  const GnssEpoch e = rx.observe(0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), {}, &tr);
  int n[3] = {0, 0, 0};
  for (const auto& x : e.obs) ++n[static_cast<int>(x.sys)];
  EXPECT_GE(n[0], 5);  // GPS
  EXPECT_GE(n[1], 4);  // Galileo
  EXPECT_GE(n[2], 4);  // BeiDou MEO
  const gnss::SppResult r = gnss::solveSpp(e, nav);
  ASSERT_TRUE(r.valid) << r.status;
  EXPECT_LT((r.pos_ecef_m - tr.pos_ecef_m).norm(), 0.01);
  // Orbit radius of a GPS record.
  const Eigen::Vector3d p = gnss::keplerPosition(nav.kepler.front(), o.start_gps_s + 100);
  EXPECT_NEAR(p.norm(), 26559.7e3, 1.0);
}

}  // namespace
}  // namespace gf::sim
