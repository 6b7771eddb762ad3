// SPP on synthetic pseudoranges/Dopplers generated from the real broadcast ephemerides at a
// known position, velocity and clock: exact recovery, RAIM exclusion, mask, failure modes.
#include <cmath>

#include <gtest/gtest.h>

#include "estimator/gnss/gnss_time.hpp"
#include "estimator/gnss/rinex_nav.hpp"
#include "estimator/gnss/rinex_obs.hpp"
#include "estimator/gnss/spp.hpp"
#include "estimator/gnss/spp_model.hpp"
#include "tests/estimator/gnss/gnss_test_data.hpp"

namespace gf::gnss {
namespace {

struct Truth {
  Eigen::Vector3d pos{test::kSeptX, test::kSeptY, test::kSeptZ};
  Eigen::Vector3d vel{1.5, -0.5, 0.8};  // m/s, ECEF
  double clk_gps_m = -138000.0, clk_gal_m = -137990.0, drift_mps = 12.0;
};

// Pseudorange and Doppler of every satellite of a real epoch, regenerated from our own model
// at the truth (noise-free), so the solver must return the truth.
GnssEpoch synthesize(const GnssEpoch& real, const NavData& nav, const Truth& t, const SppOptions& opt) {
  GnssEpoch ep = real;
  for (auto& o : ep.obs) {
    const double clk = o.sys == GnssSystem::Galileo ? t.clk_gal_m : t.clk_gps_m;
    for (int it = 0; it < 3; ++it) {
      detail::SppCandidate c;
      c.obs = &o;
      c.tx = satelliteAtTransmit(nav, o.sys, o.prn, ep.gps_time_s, o.pseudorange_m);
      if (!c.tx.ok) break;
      SppOptions no_mask = opt;
      no_mask.elevation_mask_deg = -90.0;
      const detail::SppRow row = detail::modelPseudorange(c, t.pos, nav, no_mask);
      o.pseudorange_m = row.predicted_m + clk;
      const double rr = row.los.dot(row.sat_vel - t.vel) + t.drift_mps -
                        kSpeedOfLight * c.tx.state.clock_drift_sps;
      o.doppler_hz = -rr / (kSpeedOfLight / o.frequency_hz);
    }
  }
  return ep;
}

class SppSynthetic : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string nav_path = test::sharedGnssFile("SEPT078M.21P");
    const std::string obs_path = test::sharedGnssFile("SEPT078M1.21O");
    if (!test::fileExists(nav_path) || !test::fileExists(obs_path)) GTEST_SKIP() << "missing test data";
    nav_ = readRinexNav(nav_path);
    epoch_ = synthesize(readRinexObs(obs_path).epochs.front(), nav_, truth_, SppOptions{});
  }
  NavData nav_;
  GnssEpoch epoch_;
  Truth truth_;
};

TEST_F(SppSynthetic, NoiseFreeRecoversPositionVelocityAndClocks) {
  const SppResult r = solveSpp(epoch_, nav_);
  ASSERT_TRUE(r.valid) << r.status;
  EXPECT_LT((r.pos_ecef_m - truth_.pos).norm(), 0.01);
  EXPECT_NEAR(r.clock_bias_m.at(GnssSystem::GPS), truth_.clk_gps_m, 0.01);
  EXPECT_NEAR(r.clock_bias_m.at(GnssSystem::Galileo), truth_.clk_gal_m, 0.01);
  ASSERT_TRUE(r.vel_valid);
  EXPECT_LT((r.vel_ecef_mps - truth_.vel).norm(), 0.02);  // Sagnac-rate term not in the generator
  EXPECT_NEAR(r.clock_drift_mps, truth_.drift_mps, 0.02);
  EXPECT_EQ(r.n_excluded, 0);
  EXPECT_TRUE(r.raim_ok);
  EXPECT_GT(r.pdop, 0.8);
  EXPECT_LT(r.pdop, 3.0);
  EXPECT_GT(r.gdop, r.pdop);
  EXPECT_NEAR(r.pdop * r.pdop, r.hdop * r.hdop + r.vdop * r.vdop, 1e-9);
  int above = 0;
  for (const auto& s : r.sats) {
    above += s.el_rad >= 15.0 * M_PI / 180.0;
    if (s.used) {
      EXPECT_LT(std::abs(s.residual_m), 0.01);
      EXPECT_GT(s.tropo_m, 2.0);
    }
  }
  EXPECT_EQ(r.n_sats, above);
}

TEST_F(SppSynthetic, RaimExcludesAFaultySatellite) {
  GnssEpoch bad = epoch_;
  const SppResult clean = solveSpp(epoch_, nav_);
  ASSERT_TRUE(clean.valid);
  int faulty = -1;
  for (std::size_t i = 0; i < clean.sats.size(); ++i)
    if (clean.sats[i].used && clean.sats[i].sys == GnssSystem::GPS) faulty = clean.sats[i].prn;
  ASSERT_GT(faulty, 0);
  for (auto& o : bad.obs)
    if (o.sys == GnssSystem::GPS && o.prn == faulty) o.pseudorange_m += 80.0;
  const SppResult r = solveSpp(bad, nav_);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.n_excluded, 1);
  EXPECT_LT((r.pos_ecef_m - truth_.pos).norm(), 0.02);
  for (const auto& s : r.sats) {
    if (s.sys == GnssSystem::GPS && s.prn == faulty) {
      EXPECT_TRUE(s.excluded);
    }
  }
  SppOptions no_raim;
  no_raim.raim = false;
  const SppResult r2 = solveSpp(bad, nav_, no_raim);
  ASSERT_TRUE(r2.valid);
  EXPECT_GT((r2.pos_ecef_m - truth_.pos).norm(), 1.0);
}

TEST_F(SppSynthetic, MaskAndTooFewSatellites) {
  SppOptions high;
  high.elevation_mask_deg = 45.0;
  const SppResult r = solveSpp(epoch_, nav_, high);
  const SppResult r15 = solveSpp(epoch_, nav_);
  ASSERT_TRUE(r.valid && r15.valid);
  EXPECT_LT(r.n_sats, r15.n_sats);
  for (const auto& s : r.sats) {
    if (s.used) {
      EXPECT_GE(s.el_rad, 45.0 * M_PI / 180.0);
    }
  }
  GnssEpoch few = epoch_;
  few.obs.resize(3);
  const SppResult f = solveSpp(few, nav_);
  EXPECT_FALSE(f.valid);
  EXPECT_EQ(f.status, "too few satellites");
  NavData empty;
  EXPECT_FALSE(solveSpp(epoch_, empty).valid);
}

TEST(SppRaim, ChiSquareThresholds) {
  EXPECT_NEAR(chiSquareThreshold(1, 1e-3), 10.83, 0.5);  // tables: 10.828
  EXPECT_NEAR(chiSquareThreshold(5, 1e-3), 20.52, 0.3);
  EXPECT_NEAR(chiSquareThreshold(10, 1e-3), 29.59, 0.3);
  EXPECT_NEAR(chiSquareThreshold(10, 0.05), 18.31, 0.2);
}

}  // namespace
}  // namespace gf::gnss
