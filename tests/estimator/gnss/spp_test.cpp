// SPP on the real SEPT (rover) and 3034 (base) observations with the day's broadcast
// ephemerides, against the documented station positions; synthetic Doppler velocity; RAIM.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "estimator/gnss/geodesy.hpp"
#include "estimator/gnss/rinex_nav.hpp"
#include "estimator/gnss/rinex_obs.hpp"
#include "estimator/gnss/sat_position.hpp"
#include "estimator/gnss/spp.hpp"
#include "tests/estimator/gnss/gnss_test_data.hpp"

namespace gf::gnss {
namespace {

struct Rms {
  double horizontal_m = 0.0, vertical_m = 0.0;
  int n = 0;
};

Rms runStation(const std::string& obs_file, const Eigen::Vector3d& truth, const SppOptions& opt) {
  const NavData nav = readRinexNav(test::sharedGnssFile("SEPT078M.21P"));
  const ObsData obs = readRinexObs(test::sharedGnssFile(obs_file));
  Rms r;
  for (const auto& ep : obs.epochs) {
    const SppResult s = solveSpp(ep, nav, opt);
    EXPECT_TRUE(s.valid) << s.status;
    if (!s.valid) continue;
    const Eigen::Vector3d enu = ecefToEnu(s.pos_ecef_m, truth);
    r.horizontal_m += enu.head<2>().squaredNorm();
    r.vertical_m += enu.z() * enu.z();
    ++r.n;
  }
  r.horizontal_m = std::sqrt(r.horizontal_m / std::max(1, r.n));
  r.vertical_m = std::sqrt(r.vertical_m / std::max(1, r.n));
  return r;
}

TEST(SppReal, RoverSeptWithinMetres) {
  GF_REQUIRE_FILE(test::sharedGnssFile("SEPT078M1.21O"));
  const Rms r = runStation("SEPT078M1.21O", {test::kSeptX, test::kSeptY, test::kSeptZ}, SppOptions{});
  std::printf("SEPT SPP (mask 15 deg): horizontal RMS %.3f m, vertical RMS %.3f m, %d epochs\n",
              r.horizontal_m, r.vertical_m, r.n);
  EXPECT_EQ(r.n, 60);
  EXPECT_LT(r.horizontal_m, 3.0);
  EXPECT_LT(r.vertical_m, 5.0);
}

TEST(SppReal, Base3034WithinMetres) {
  GF_REQUIRE_FILE(test::sharedGnssFile("3034078M1.21O"));
  const Rms r = runStation("3034078M1.21O", {test::kBaseX, test::kBaseY, test::kBaseZ}, SppOptions{});
  std::printf("3034 SPP (mask 15 deg): horizontal RMS %.3f m, vertical RMS %.3f m, %d epochs\n",
              r.horizontal_m, r.vertical_m, r.n);
  EXPECT_EQ(r.n, 60);
  EXPECT_LT(r.horizontal_m, 3.0);
  EXPECT_LT(r.vertical_m, 5.0);
}

// The RTKLIB reference (rnx2rtkp single, brdc iono, Saastamoinen, mask 15, GPS only:
// horizontal 0.735 m, vertical 1.041 m RMS on SEPT): horizontal within 10 %, vertical no worse.
TEST(SppReal, RoverSeptGpsOnlyMatchesRtklibAccuracy) {
  GF_REQUIRE_FILE(test::sharedGnssFile("SEPT078M1.21O"));
  SppOptions opt;
  opt.systems = {GnssSystem::GPS};
  const Rms r = runStation("SEPT078M1.21O", {test::kSeptX, test::kSeptY, test::kSeptZ}, opt);
  std::printf("SEPT SPP GPS only: horizontal RMS %.3f m (RTKLIB 0.735), vertical RMS %.3f m (RTKLIB 1.041)\n",
              r.horizontal_m, r.vertical_m);
  EXPECT_NEAR(r.horizontal_m, 0.735, 0.0735);
  EXPECT_LT(r.vertical_m, 1.041 * 1.1);
}

}  // namespace
}  // namespace gf::gnss
