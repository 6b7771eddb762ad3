// Cross-check against RTKLIB (Debian package rtklib, not a build dependency): run rnx2rtkp in
// single-point mode with broadcast ephemerides, Klobuchar and Saastamoinen, mask 15 deg, on
// the same files, and compare per epoch: position and per-satellite pseudorange residuals
// (a check of satellite position + clock + atmosphere, independent code).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "estimator/gnss/ephemeris.hpp"
#include "estimator/gnss/gnss_time.hpp"
#include "estimator/gnss/rinex_nav.hpp"
#include "estimator/gnss/rinex_obs.hpp"
#include "estimator/gnss/spp.hpp"
#include "tests/estimator/gnss/gnss_test_data.hpp"

namespace gf::gnss {
namespace {

struct RtkEpoch {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  std::map<std::string, double> resid_m;  // "G17" -> pseudorange residual
};

// Reads the xyz .pos output and the .pos.stat ($SAT lines) of rnx2rtkp, keyed by tow (ms).
std::map<long, RtkEpoch> readRtklib(const std::string& pos, const std::string& stat) {
  std::map<long, RtkEpoch> out;
  std::ifstream p(pos);
  for (std::string line; std::getline(p, line);) {
    if (line.empty() || line[0] == '%') continue;
    std::istringstream ss(line);
    int week = 0;
    double tow = 0;
    RtkEpoch e;
    ss >> week >> tow >> e.pos.x() >> e.pos.y() >> e.pos.z();
    out[std::lround(tow * 1e3)] = e;
  }
  std::ifstream s(stat);
  for (std::string line; std::getline(s, line);) {
    if (line.rfind("$SAT,", 0) != 0) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (f.size() > 7) out[std::lround(std::stod(f[2]) * 1e3)].resid_m[f[3]] = std::stod(f[7]);
  }
  return out;
}

bool haveRnx2rtkp() { return std::system("command -v rnx2rtkp > /dev/null 2>&1") == 0; }

void compareStation(const std::string& obs_name) {
  const std::string obs = test::sharedGnssFile(obs_name), nav = test::sharedGnssFile("SEPT078M.21P");
  if (!test::fileExists(obs) || !test::fileExists(nav)) GTEST_SKIP() << "missing test data: " << obs;
  if (!haveRnx2rtkp()) GTEST_SKIP() << "rnx2rtkp (Debian package rtklib) not installed";
  const std::string dir = ::testing::TempDir();
  const std::string conf = dir + "gf_spp_rtklib.conf", pos = dir + "gf_spp_" + obs_name + ".pos";
  std::ofstream(conf) << "pos1-posmode =single\npos1-elmask =15\npos1-ionoopt =brdc\n"
                         "pos1-tropopt =saas\npos1-sateph =brdc\npos1-navsys =25\nout-solformat =xyz\nout-timeform =tow\n";
  const std::string cmd = "rnx2rtkp -k " + conf + " -y 2 -o " + pos + " " + obs + " " + nav + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto rtk = readRtklib(pos, pos + ".stat");
  int n_rtk = 0;
  for (const auto& [tow_ms, e] : rtk) n_rtk += !e.pos.isZero();
  ASSERT_EQ(n_rtk, 60);
  const NavData n = readRinexNav(nav);
  double max_pos = 0.0, max_res = 0.0, max_res_gal = 0.0, sum_pos = 0.0;
  int n_res = 0;
  for (const auto& ep : readRinexObs(obs).epochs) {
    const SppResult r = solveSpp(ep, n);
    ASSERT_TRUE(r.valid);
    const auto it = rtk.find(std::lround(toWeekTow(r.gps_time_s).tow_s * 1e3));
    ASSERT_TRUE(it != rtk.end() && !it->second.pos.isZero());
    const double d = (r.pos_ecef_m - it->second.pos).norm();
    max_pos = std::max(max_pos, d), sum_pos += d;
    for (const auto& s : r.sats) {
      char id[8];
      std::snprintf(id, sizeof id, "%c%02d", systemLetter(s.sys), s.prn);
      const auto rr = it->second.resid_m.find(id);
      if (!s.used || rr == it->second.resid_m.end()) continue;
      // Galileo: RTKLIB may pick another broadcast record (I/NAV vs F/NAV, IODnav): looser.
      double& m = s.sys == GnssSystem::Galileo ? max_res_gal : max_res;
      m = std::max(m, std::abs(s.residual_m - rr->second));
      ++n_res;
    }
  }
  std::printf("%s vs RTKLIB rnx2rtkp: 3-D position difference mean %.3f m, max %.3f m; "
              "pseudorange residual difference max %.3f m (GPS+QZSS), %.3f m (Galileo) over %d "
              "satellite-epochs\n",
              obs_name.c_str(), sum_pos / 60.0, max_pos, max_res, max_res_gal, n_res);
  EXPECT_LT(max_pos, 1.0);
  EXPECT_LT(max_res, 1.0);
  EXPECT_LT(max_res_gal, 3.0);
  EXPECT_GT(n_res, 60 * 15);
}

TEST(SppRtklib, RoverSeptMatchesRnx2rtkp) {
  compareStation("SEPT078M1.21O");
  EXPECT_FALSE(::testing::Test::HasFailure());
}
TEST(SppRtklib, Base3034MatchesRnx2rtkp) {
  compareStation("3034078M1.21O");
  EXPECT_FALSE(::testing::Test::HasFailure());
}

}  // namespace
}  // namespace gf::gnss
