// Anchor filter (default GNSS fusion path) on synthetic epochs of the real ELKO ephemeris: a
// straight drive with a known anchor, yaw and receiver clock.
#include <gtest/gtest.h>

#include "estimator/gnss_fusion/anchor_filter.hpp"
#include "estimator/gnss_fusion/global_init.hpp"
#include "tests/estimator/factors/factor_test_utils.hpp"
#include "tests/estimator/gnss_fusion/synthetic_gnss.hpp"

namespace gf::gnss_fusion {
namespace {

using namespace gf::gnss_fusion::test;

class AnchorFilterTest : public ElkoDriveTest {
 protected:
  RxTruth truthAt(int k) const {
    RxTruth t;
    t.pos_ecef = drive_.ecef(drive_.pw(k));
    t.vel_ecef = drive_.velEcef();
    t.clk_m = 1500.0 + 0.3 * k;  // drift 0.3 m/s
    t.clk_gal_m = t.clk_m + 10.0;
    t.clk_bds_m = t.clk_m - 10.0;
    return t;
  }
  /// Filter started 1.5 m / 0.03 rad off the truth, run over `epochs` epochs; `keep`: how many
  /// satellites of each epoch are kept (all when < 0); `nlos_m`: extra delay on the first one.
  AnchorFilter run(int epochs, std::mt19937_64* rng, int keep = -1, double nlos_m = 0, int* gated = nullptr) {
    AnchorFilterInit in;
    in.ref = drive_.ref;
    in.anchor = drive_.anchor + Eigen::Vector3d(1.5, -1.0, 1.5);
    in.yaw = drive_.yaw + 0.03;
    in.drift_mps = 0.3;
    in.clock_m = {{0, 1500.0}, {1, 1510.0}, {2, 1490.0}};
    in.sigma_anchor_h_m = 2.0;  // consistent with the initial error above
    in.sigma_anchor_v_m = 4.0;
    AnchorFilter f;
    f.reset(in);
    GnssFusionOptions o;
    o.elevation_mask_deg = 10.0;
    const AnchorFilterNoise n;
    for (int k = 1; k <= epochs; ++k) {
      GnssEpoch ep = makeEpoch(nav_, t0_ + k, toNs(k), truthAt(k), rng);
      if (keep >= 0 && static_cast<int>(ep.obs.size()) > keep) ep.obs.resize(static_cast<std::size_t>(keep));
      if (nlos_m > 0)  // on the highest satellite (smallest reported std)
        std::min_element(ep.obs.begin(), ep.obs.end(), [](const auto& a, const auto& b) {
          return a.pr_std_m < b.pr_std_m;
        })->pseudorange_m += nlos_m;
      const Eigen::Vector3d p_w = drive_.pw(k);
      f.predict(k, drive_.vel_w.norm(), p_w, n);
      PreparedEpoch pe = prepareEpoch(ep, nav_, f.toEcef(p_w), o);
      const AnchorUpdate u = f.update(pe, p_w, drive_.vel_w, n, true);
      if (gated) *gated += u.gated;
    }
    return f;
  }
};

TEST_F(AnchorFilterTest, ConvergesToAnchorYawAndClockNoiseFree) {
  const AnchorFilter f = run(30, nullptr);
  const Eigen::Vector3d p = drive_.pw(30);
  // ENU of the newest position from 2.3 m to below 0.15 m, yaw from 0.03 to below 0.01 rad
  // (measured 0.05 m, 0.0036 rad: the filter weights the noise-free data as the receiver's noise).
  EXPECT_LT((f.toEcef(p) - drive_.ecef(p)).norm(), 0.15);
  EXPECT_NEAR(f.yaw(), drive_.yaw, 0.01);
  EXPECT_NEAR(f.drift(), 0.3, 0.01);
  EXPECT_NEAR(f.clocks().at(1) - f.clocks().at(0), 10.0, 0.05);
  EXPECT_LT(f.sigmas().head<3>().norm(), 1.0);
}

TEST_F(AnchorFilterTest, NoisyEpochsAverageBelowSingleEpochError) {
  std::mt19937_64 rng(7);
  const AnchorFilter f = run(60, &rng);
  const Eigen::Vector3d p = drive_.pw(60);
  EXPECT_LT((f.toEcef(p) - drive_.ecef(p)).norm(), 0.5);
  EXPECT_NEAR(f.yaw(), drive_.yaw, 0.01);
}

TEST_F(AnchorFilterTest, InnovationTestRejectsNlosDelay) {
  int gated = 0;
  const AnchorFilter f = run(20, nullptr, -1, 25.0, &gated);
  EXPECT_GE(gated, 18);  // all but the first epochs (the initial state is still uncertain)
  const Eigen::Vector3d p = drive_.pw(20);
  EXPECT_LT((f.toEcef(p) - drive_.ecef(p)).norm(), 0.15);  // as without the NLOS satellite
}

TEST_F(AnchorFilterTest, ThreeSatellitesStillReduceTheError) {
  const AnchorFilter f = run(30, nullptr, 3);
  const Eigen::Vector3d p = drive_.pw(30);
  const double err0 = Eigen::Vector3d(1.5, -1.0, 1.5).norm();
  EXPECT_LT((f.toEcef(p) - drive_.ecef(p)).norm(), 0.5 * err0);
}

}  // namespace
}  // namespace gf::gnss_fusion
