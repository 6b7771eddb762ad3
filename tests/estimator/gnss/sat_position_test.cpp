#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "estimator/gnss/geodesy.hpp"
#include "estimator/gnss/gnss_time.hpp"
#include "estimator/gnss/rinex_nav.hpp"
#include "estimator/gnss/sat_position.hpp"
#include "tests/estimator/gnss/gnss_test_data.hpp"

namespace gf::gnss {
namespace {

// Inertial speed from the ECEF state must satisfy the vis-viva equation v^2 = GM (2/r - 1/a)
// (broadcast harmonic corrections perturb it by ~1e-4).
void expectVisViva(const KeplerEphemeris& e, const SatState& s, double gm) {
  const Eigen::Vector3d omega(0, 0, e.sys == GnssSystem::BeiDou ? kOmegaEarthBds : kOmegaEarthWgs84);
  const Eigen::Vector3d v_inertial = s.vel_ecef_mps + omega.cross(s.pos_ecef_m);
  const double r = s.pos_ecef_m.norm(), a = e.sqrt_a * e.sqrt_a;
  EXPECT_NEAR(v_inertial.squaredNorm() / (gm * (2.0 / r - 1.0 / a)), 1.0, 2e-3) << e.prn;
}

TEST(SatPosition, RealGpsGalileoQzssOrbitRadii) {
  const std::string path = test::sharedGnssFile("SEPT078M.21P");
  GF_REQUIRE_FILE(path);
  const NavData nav = readRinexNav(path);
  int n_gps = 0;
  for (const auto& e : nav.kepler) {
    const SatState s = keplerSatState(e, e.toe_s + 900.0);
    const double r_km = s.pos_ecef_m.norm() / 1e3;
    if (e.sys == GnssSystem::GPS) {
      EXPECT_NEAR(r_km, 26560.0, 600.0) << "G" << e.prn;
      EXPECT_NEAR(s.vel_ecef_mps.norm(), 3200.0, 1000.0);
      expectVisViva(e, s, kGmGps);
      ++n_gps;
    }
    if (e.sys == GnssSystem::Galileo) {
      EXPECT_NEAR(r_km, 29600.0, 300.0) << "E" << e.prn;
      expectVisViva(e, s, kGmGalileo);
    }
    if (e.sys == GnssSystem::QZSS) {
      EXPECT_NEAR(r_km, 42164.0, 3500.0) << "J" << e.prn;  // IGSO/QZO, e ~ 0.075
      expectVisViva(e, s, kGmGps);
    }
  }
  EXPECT_GT(n_gps, 20);
}

TEST(SatPosition, BeidouMeoIgsoFromShippedFile) {
  const std::string path = test::assetGnssFile("ELKO00USA_R_20182100000_01D_MN.rnx");
  GF_REQUIRE_FILE(path);
  const NavData nav = readRinexNav(path);
  int n = 0;
  for (const auto& e : nav.kepler) {
    if (e.sys != GnssSystem::BeiDou || e.health != 0) continue;  // test-phase records are unhealthy
    const SatState s = keplerSatState(e, e.toe_s + 600.0);
    const double r_km = s.pos_ecef_m.norm() / 1e3;
    EXPECT_TRUE(std::abs(r_km - 27906.0) < 400.0 || std::abs(r_km - 42164.0) < 1500.0) << "C" << e.prn << " " << r_km;
    expectVisViva(e, s, kGmGalileo);
    ++n;
  }
  EXPECT_GT(n, 50);
}

// A synthetic BeiDou GEO: circular, geosynchronous, elements given in the ICD's frame tilted by
// 5 deg (i0 = 5 deg, node at 180 deg). After the ICD's Rz(we tk) Rx(-5 deg) rotation the
// satellite must sit on the equator, nearly fixed in ECEF, for hours.
TEST(SatPosition, BeidouGeoRotationKeepsSatelliteOnEquator) {
  KeplerEphemeris e;
  e.sys = GnssSystem::BeiDou, e.prn = 3;
  const double a = std::cbrt(kGmGalileo / (kOmegaEarthBds * kOmegaEarthBds));  // geosynchronous
  e.sqrt_a = std::sqrt(a), e.e = 0.0, e.i0 = 5.0 * M_PI / 180.0, e.m0 = 0.3, e.omega = 0.0;
  e.toe_sow = 302400.0, e.toe_s = e.toc_s = 1.3e9;
  e.omega0 = M_PI + kOmegaEarthBds * e.toe_sow;
  const Eigen::Vector3d p0 = keplerPosition(e, e.toe_s);
  EXPECT_NEAR(p0.norm(), a, 1.0);
  for (double dt : {-7200.0, -3600.0, 0.0, 3600.0, 7200.0}) {
    const Eigen::Vector3d p = keplerPosition(e, e.toe_s + dt);
    EXPECT_NEAR(ecefToGeodetic(p).lat_rad * 180 / M_PI, 0.0, 1e-6) << dt;
    EXPECT_LT((p - p0).norm(), 1.0) << dt;
  }
  EXPECT_TRUE(isBeidouGeo(GnssSystem::BeiDou, 3));
  EXPECT_TRUE(isBeidouGeo(GnssSystem::BeiDou, 60));
  EXPECT_FALSE(isBeidouGeo(GnssSystem::BeiDou, 16));
  EXPECT_FALSE(isBeidouGeo(GnssSystem::GPS, 3));
}

TEST(SatPosition, ClockHasRelativisticTermAndDrift) {
  KeplerEphemeris e;
  e.sqrt_a = 5153.7, e.e = 0.02, e.m0 = 1.0, e.toe_s = e.toc_s = 1.0e9, e.toe_sow = 0.0;
  e.af0 = 1e-4, e.af1 = 1e-11, e.af2 = 0.0;
  const double t = e.toe_s + 600.0;
  double ek = 0.0;
  keplerPosition(e, t, &ek);
  const double rel = -4.442807633e-10 * e.e * e.sqrt_a * std::sin(ek);  // IS-GPS-200 F
  EXPECT_NEAR(keplerClock(e, t), e.af0 + e.af1 * 600.0 + rel, 1e-15);
  EXPECT_GT(std::abs(rel), 1e-9);
  EXPECT_NEAR(keplerSatState(e, t).clock_drift_sps, e.af1, 1e-11);
  e.tgd_s = -5e-9;
  EXPECT_DOUBLE_EQ(singleFrequencyGroupDelay(e), -5e-9);
  e.sys = GnssSystem::Galileo, e.tgd2_s = 3e-9, e.codes = 517;  // I/NAV: BGD E5b/E1
  EXPECT_DOUBLE_EQ(singleFrequencyGroupDelay(e), 3e-9);
  e.codes = 258;  // F/NAV: BGD E5a/E1
  EXPECT_DOUBLE_EQ(singleFrequencyGroupDelay(e), -5e-9);
}

TEST(SatPosition, SelectionTransmitTimeAndEarthRotation) {
  const std::string path = test::sharedGnssFile("SEPT078M.21P");
  GF_REQUIRE_FILE(path);
  const NavData nav = readRinexNav(path);
  const double t = fromWeekTow(2149, 475200.0);  // 2021-03-19 12:00 GPST
  const KeplerEphemeris* e = selectEphemeris(nav, GnssSystem::GPS, 17, t);
  ASSERT_NE(e, nullptr);
  for (const auto& o : nav.kepler) {
    if (o.sys == GnssSystem::GPS && o.prn == 17) {
      EXPECT_LE(std::abs(t - e->toe_s), std::abs(t - o.toe_s) + 1e-9);
    }
  }
  EXPECT_EQ(selectEphemeris(nav, GnssSystem::GPS, 17, t + 86400.0 * 3), nullptr);
  const KeplerEphemeris* gal = selectEphemeris(nav, GnssSystem::Galileo, 8, t);
  ASSERT_NE(gal, nullptr);
  EXPECT_FALSE(gal->isGalileoFnav());
  const double pr = 20347196.273;
  const TransmitSat tx = satelliteAtTransmit(nav, GnssSystem::GPS, 17, t, pr);
  ASSERT_TRUE(tx.ok);
  EXPECT_NEAR(tx.t_tx_gps_s, t - pr / kSpeedOfLight - tx.state.clock_s, 1e-12);
  // Earth rotation during ~70 ms moves an equatorial GPS satellite by ~ r * omega * tau ~ 130 m.
  const Eigen::Vector3d p(26.56e6, 0.0, 0.0);
  const Eigen::Vector3d q = earthRotation(p, 0.07);
  EXPECT_NEAR((q - p).norm(), 26.56e6 * kOmegaEarthWgs84 * 0.07, 1e-3);
  EXPECT_LT(q.y(), 0.0);  // the frame rotated east: the satellite appears further west
}

}  // namespace
}  // namespace gf::gnss
