// Synthetic GNSS epochs for the fusion tests: pseudoranges and Dopplers of every satellite of
// the real ELKO broadcast ephemeris above 10 deg, generated with the estimator's own models
// (estimator/gnss) at a known antenna position/velocity and receiver clock.
#pragma once

#include <random>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "estimator/gnss/geodesy.hpp"
#include "estimator/gnss/rinex_nav.hpp"
#include "estimator/gnss/sat_position.hpp"
#include "estimator/gnss/spp_model.hpp"
#include "estimator/gnss_fusion/gnss_factors.hpp"
#include "tests/estimator/gnss/gnss_test_data.hpp"

namespace gf::gnss_fusion::test {

struct RxTruth {
  Eigen::Vector3d pos_ecef, vel_ecef;
  double clk_m = 1500.0, clk_gal_m = 1510.0, clk_bds_m = 1490.0, drift_mps = 0.3;
};

inline double clockFor(const RxTruth& t, GnssSystem s) {
  return s == GnssSystem::Galileo ? t.clk_gal_m : (s == GnssSystem::BeiDou ? t.clk_bds_m : t.clk_m);
}

/// Middle of the nav file's GPS records (GPS s).
inline double navMidTime(const gnss::NavData& nav) {
  double lo = 1e30, hi = -1e30;
  for (const auto& e : nav.kepler)
    if (e.sys == GnssSystem::GPS) lo = std::min(lo, e.toe_s), hi = std::max(hi, e.toe_s);
  return 0.5 * (lo + hi);
}

/// One epoch; noise std pr_sigma (m) / sin(el) and rr_sigma (m/s) / sin(el) when rng is given.
inline GnssEpoch makeEpoch(const gnss::NavData& nav, double gps_t, TimeNs t_ns, const RxTruth& t,
                           std::mt19937_64* rng = nullptr, double pr_sigma = 0.5, double rr_sigma = 0.05) {
  GnssEpoch ep;
  ep.t_ns = t_ns;
  ep.gps_time_s = gps_t;
  std::set<std::pair<int, int>> seen;
  std::normal_distribution<double> N(0, 1);
  for (const auto& k : nav.kepler) {
    if (k.sys != GnssSystem::GPS && k.sys != GnssSystem::Galileo && k.sys != GnssSystem::BeiDou) continue;
    if (!seen.insert({static_cast<int>(k.sys), k.prn}).second) continue;
    GnssObservation o;
    o.sys = k.sys;
    o.prn = k.prn;
    o.pseudorange_m = 2.2e7;
    o.frequency_hz = k.sys == GnssSystem::BeiDou ? 1561.098e6 : 1575.42e6;
    gnss::SppOptions so;
    so.elevation_mask_deg = -90;
    bool ok = true;
    gnss::detail::SppRow row;
    gnss::detail::SppCandidate c;
    for (int it = 0; it < 3 && ok; ++it) {
      c.obs = &o;
      c.tx = gnss::satelliteAtTransmit(nav, o.sys, o.prn, gps_t, o.pseudorange_m);
      if (!c.tx.ok) ok = false;
      else row = gnss::detail::modelPseudorange(c, t.pos_ecef, nav, so), o.pseudorange_m = row.predicted_m + clockFor(t, o.sys);
    }
    if (!ok || row.azel.el_rad < 10.0 * M_PI / 180.0) continue;
    const double sin_el = std::sin(row.azel.el_rad);
    const double rr = row.los.dot(row.sat_vel - t.vel_ecef) + t.drift_mps - gnss::kSpeedOfLight * c.tx.state.clock_drift_sps;
    const double lambda = gnss::kSpeedOfLight / o.frequency_hz;
    o.doppler_hz = -(rr + (rng ? rr_sigma / sin_el * N(*rng) : 0.0)) / lambda;
    if (rng) o.pseudorange_m += pr_sigma / sin_el * N(*rng);
    o.pr_std_m = pr_sigma / sin_el;
    o.dopp_std_hz = rr_sigma / sin_el / lambda;
    o.cn0_dbhz = 45;
    o.lock_count = 20;
    ep.obs.push_back(o);
  }
  return ep;
}

/// A straight drive in the local frame w, mapped into ENU by yaw + anchor about ref.
struct Drive {
  EnuReference ref;
  double yaw = 0.6;                                 // rad
  Eigen::Vector3d anchor{3.0, -2.0, 1.0};           // m, origin of w in ENU
  Eigen::Vector3d vel_w{1.0, 0.2, 0.0};             // m/s, local
  Eigen::Vector3d pw(double t) const { return vel_w * t; }
  Eigen::Vector3d ecef(const Eigen::Vector3d& p_w) const {
    return ref.ref_ecef + ref.R_ecef_enu * (rotZ(yaw, p_w) + anchor);
  }
  Eigen::Vector3d velEcef() const { return ref.R_ecef_enu * rotZ(yaw, vel_w); }
};

/// Fixture base: the ELKO broadcast ephemeris (skips when the file is missing), the GPS time
/// at its middle, and a drive about ELKO's position.
class ElkoDriveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string path = gnss::test::assetGnssFile("ELKO00USA_R_20182100000_01D_MN.rnx");
    GF_REQUIRE_FILE(path);
    nav_ = gnss::readRinexNav(path);
    t0_ = navMidTime(nav_);
    drive_.ref = enuReferenceAt(gnss::geodeticToEcef({40.8324 * M_PI / 180, -115.7631 * M_PI / 180, 1600.0}));
  }
  gnss::NavData nav_;
  double t0_ = 0;  // GPS seconds
  Drive drive_;
};

}  // namespace gf::gnss_fusion::test
