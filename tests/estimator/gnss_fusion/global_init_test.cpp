// GNSS global initialization, screening and few-satellite constraints on synthetic epochs
// generated from the real ELKO broadcast ephemeris.
#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include "estimator/gnss/spp.hpp"
#include "estimator/gnss_fusion/global_init.hpp"
#include "tests/estimator/factors/factor_test_utils.hpp"
#include "tests/estimator/gnss_fusion/synthetic_gnss.hpp"

namespace gf::gnss_fusion {
namespace {

using namespace gf::gnss_fusion::test;

class GnssInitTest : public ElkoDriveTest {
 protected:
  // Samples of a 12 s straight drive at 1 Hz, screened at each epoch's SPP fix.
  std::vector<InitSample> samples(std::mt19937_64* rng) const {
    std::vector<InitSample> out;
    GnssFusionOptions o;
    for (int k = 0; k < 12; ++k) {
      RxTruth t;
      t.pos_ecef = drive_.ecef(drive_.pw(k));
      t.vel_ecef = drive_.velEcef();
      t.drift_mps = 0.3 + 0.01 * k;
      const GnssEpoch ep = makeEpoch(nav_, t0_ + k, toNs(k), t, rng);
      const gnss::SppResult spp = gnss::solveSpp(ep, nav_);
      EXPECT_TRUE(spp.valid);
      InitSample s;
      s.epoch = prepareEpoch(ep, nav_, spp.pos_ecef_m, o);
      s.spp_ecef = spp.pos_ecef_m;
      s.p_w = drive_.pw(k);
      s.v_w = drive_.vel_w;
      out.push_back(s);
    }
    return out;
  }
  // A receiver standing at the drive's origin.
  RxTruth standing() const {
    RxTruth t;
    t.pos_ecef = drive_.ecef(Eigen::Vector3d::Zero());
    t.vel_ecef.setZero();
    return t;
  }
};

TEST_F(GnssInitTest, RecoversAnchorYawAndDriftNoiseFree) {
  const auto s = samples(nullptr);
  ASSERT_GE(s.front().epoch.usable(), 5);
  const GlobalInitResult r = globalInit(s);
  ASSERT_TRUE(r.ok) << r.status;
  EXPECT_NEAR(r.yaw_scale, 1.0, 0.01);
  const Eigen::Vector3d anchor_ecef = r.ref.ref_ecef + r.ref.R_ecef_enu * r.anchor_enu;
  const Eigen::Vector3d truth = drive_.ecef(Eigen::Vector3d::Zero());
  EXPECT_LT((anchor_ecef - truth).norm(), 0.05);
  // Yaw is relative to the ENU of r.ref (a few metres from drive_.ref: same to ~1e-6 rad).
  EXPECT_NEAR(r.yaw_rad, drive_.yaw, 1e-3);
  EXPECT_NEAR(r.drift_mps.front(), 0.3, 0.01);
  EXPECT_NEAR(r.clock_m.front().at(0), 1500.0, 0.1);
  EXPECT_LT(r.pr_rms_m, 0.05);
}

TEST_F(GnssInitTest, RecoversWithNoise) {
  std::mt19937_64 rng(42);
  const GlobalInitResult r = globalInit(samples(&rng));
  ASSERT_TRUE(r.ok) << r.status;
  const Eigen::Vector3d anchor_ecef = r.ref.ref_ecef + r.ref.R_ecef_enu * r.anchor_enu;
  EXPECT_LT((anchor_ecef - drive_.ecef(Eigen::Vector3d::Zero())).norm(), 1.0);
  EXPECT_NEAR(r.yaw_rad, drive_.yaw, 0.05);
}

TEST_F(GnssInitTest, StandingStillYawIsNotObservable) {
  drive_.vel_w.setZero();
  const GlobalInitResult r = globalInit(samples(nullptr));
  EXPECT_FALSE(r.ok);
}

TEST_F(GnssInitTest, ResidualTestRejectsNlosSatellite) {
  const RxTruth t = standing();
  GnssEpoch ep = makeEpoch(nav_, t0_, 0, t);
  GnssFusionOptions o;
  PreparedEpoch p0 = prepareEpoch(ep, nav_, t.pos_ecef, o);
  int victim = -1;
  for (std::size_t k = 0; k < p0.sats.size(); ++k)
    if (p0.sats[k].usable() && p0.sats[k].sys == GnssSystem::GPS) victim = static_cast<int>(k);
  ASSERT_GE(victim, 0);
  ep.obs[static_cast<std::size_t>(victim)].pseudorange_m += 25.0;  // NLOS extra delay
  PreparedEpoch p = prepareEpoch(ep, nav_, t.pos_ecef, o);
  const int before = p.usable();
  EXPECT_EQ(residualTest(p, t.pos_ecef, nullptr, o), 1);
  EXPECT_EQ(p.sats[static_cast<std::size_t>(victim)].reject, Reject::Residual);
  EXPECT_EQ(p.usable(), before - 1);
  // Screening: the elevation mask and the C/N0 threshold reject as configured.
  for (const auto& s : p.sats)
    if (s.el_rad < 30.0 * M_PI / 180.0 && s.reject != Reject::NoEphemeris) {
      EXPECT_EQ(s.reject, Reject::Elevation);
    }
  GnssEpoch weak = ep;
  for (auto& obs : weak.obs) obs.cn0_dbhz = 20;
  EXPECT_EQ(prepareEpoch(weak, nav_, t.pos_ecef, o).usable(), 0);
  o.use_cn0_check = false;
  EXPECT_GT(prepareEpoch(weak, nav_, t.pos_ecef, o).usable(), 0);
}

// Window mode: a 5 m NLOS delay passes the coarse residual test (8 m) but not the innovation
// test against the predicted clock; a wrong clock prediction falls back to the group's median;
// a wider prediction sigma (a long gap since the last solved clock) lets it through.
TEST_F(GnssInitTest, InnovationTestRejectsSmallNlosDelay) {
  const RxTruth t = standing();
  GnssEpoch ep = makeEpoch(nav_, t0_, 0, t);
  GnssFusionOptions o;
  o.pr_sigma_m = 0.3;
  PreparedEpoch p0 = prepareEpoch(ep, nav_, t.pos_ecef, o);
  std::size_t victim = p0.sats.size();
  int gps = 0;
  for (std::size_t k = 0; k < p0.sats.size(); ++k) {  // the highest GPS satellite: smallest sigma
    if (!p0.sats[k].usable() || p0.sats[k].sys != GnssSystem::GPS) continue;
    ++gps;
    if (victim == p0.sats.size() || p0.sats[k].el_rad > p0.sats[victim].el_rad) victim = k;
  }
  ASSERT_LT(victim, p0.sats.size());
  ASSERT_GE(gps, 4);
  ASSERT_LT(4.0 * std::hypot(p0.sats[victim].sigma_pr_m, 0.5), 5.0);
  ep.obs[victim].pseudorange_m += 5.0;
  const std::map<int, double> clock = {{0, t.clk_m}};
  PreparedEpoch coarse = prepareEpoch(ep, nav_, t.pos_ecef, o);
  EXPECT_EQ(residualTest(coarse, t.pos_ecef, &clock, o), 0);
  PreparedEpoch p = coarse;
  EXPECT_EQ(innovationTest(p, t.pos_ecef, clock, 4.0, 0.5), 1);
  EXPECT_EQ(p.sats[victim].reject, Reject::Residual);
  PreparedEpoch off = coarse;
  EXPECT_EQ(innovationTest(off, t.pos_ecef, {{0, t.clk_m + 30.0}}, 4.0, 0.5), 1);
  EXPECT_EQ(off.sats[victim].reject, Reject::Residual);
  PreparedEpoch wide = coarse;
  EXPECT_EQ(innovationTest(wide, t.pos_ecef, clock, 4.0, 2.0), 0);
  // Groups without a prediction are not tested.
  PreparedEpoch none = coarse;
  EXPECT_EQ(innovationTest(none, t.pos_ecef, {}, 4.0, 0.5), 0);
}

TEST_F(GnssInitTest, ThreeSatellitesStillConstrainTheAnchor) {
  // Local poses known, yaw and clock known: 3 satellites over 3 epochs fix the anchor.
  GnssFusionOptions o;
  std::vector<PreparedEpoch> eps;
  for (int k = 0; k < 3; ++k) {
    RxTruth t;
    t.pos_ecef = drive_.ecef(drive_.pw(k));
    t.vel_ecef = drive_.velEcef();
    PreparedEpoch p = prepareEpoch(makeEpoch(nav_, t0_ + k, toNs(k), t), nav_, t.pos_ecef, o);
    int kept = 0;
    for (auto& s : p.sats)
      if (s.usable() && (s.sys != GnssSystem::GPS || ++kept > 3)) s.reject = Reject::Cn0;
    ASSERT_EQ(p.usable(), 3);
    eps.push_back(p);
  }
  double anchor[3] = {drive_.anchor.x() + 4.0, drive_.anchor.y() - 3.0, drive_.anchor.z() + 2.0};
  double yaw[1] = {drive_.yaw}, clk[1] = {1500.0}, clk2[1] = {1500.0};
  std::vector<::gf::test::PoseBlock> poses;
  poses.reserve(4);
  for (int k = 0; k < 4; ++k) poses.emplace_back(drive_.pw(k), Eigen::Quaterniond::Identity());
  ceres::Problem problem;
  for (int k = 0; k < 3; ++k)
    for (const auto& s : eps[static_cast<std::size_t>(k)].sats)
      if (s.usable())
        problem.AddResidualBlock(PseudorangeFactor::create(PseudorangeFactor(s.pr_m, s.sat_pos, s.corr_m, 1.0, 0.0, Eigen::Vector3d::Zero(), drive_.ref)),
                                 nullptr, poses[static_cast<std::size_t>(k)].x, poses[static_cast<std::size_t>(k) + 1].x, clk, clk2, anchor, yaw);
  for (auto& p : poses) problem.SetParameterBlockConstant(p.x);
  problem.SetParameterBlockConstant(yaw);
  problem.SetParameterBlockConstant(clk);
  problem.SetParameterBlockConstant(clk2);
  ceres::Solver::Options so;
  ceres::Solver::Summary sum;
  ceres::Solve(so, &problem, &sum);
  EXPECT_LT((Eigen::Vector3d(anchor[0], anchor[1], anchor[2]) - drive_.anchor).norm(), 0.05);
}

}  // namespace
}  // namespace gf::gnss_fusion
