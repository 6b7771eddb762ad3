// The simulated receiver against RTKLIB (Debian package rtklib, not a build dependency):
// record a 60 s open-sky drive on the campus lawn (camera off), export RINEX 3, run rnx2rtkp in
// single-point mode (broadcast iono, Saastamoinen) and require (a) RTKLIB's positions within
// 5 m (horizontal, 95 %) of the true antenna and (b) our SPP of the same files within 1 m RMS
// of RTKLIB's. A tree-avenue drive shows the NLOS degradation. Prints the measured figures
// (SPP RMS, LOS/NLOS/blocked per epoch, ray-casting cost); timing is printed, not checked.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "estimator/gnss/geodesy.hpp"
#include "estimator/gnss/rinex_nav.hpp"
#include "estimator/gnss/rinex_obs.hpp"
#include "estimator/gnss/spp.hpp"
#include "sim/gnss/gnss_export.hpp"
#include "sim/simulator.hpp"
#include "tests/sim/gnss/gnss_test_util.hpp"

namespace gf::sim {
namespace {

namespace fs = std::filesystem;
using test::gnssAsset;

struct SimRun {
  std::vector<GnssEpoch> epochs;
  std::shared_ptr<GnssTruthLog> log;
  double wall_s = 0;
};

SimRun drive(const std::vector<Waypoint>& wps, double x0, double y0, double yaw, double dur) {
  SimConfig c;
  c.world_path = gnssAsset("worlds/campus.xml");
  c.robot_path = gnssAsset("robot/robot.xml");
  c.duration_s = dur;
  c.seed = 21;
  c.camera.enabled = false;
  c.start = {x0, y0, yaw};
  c.route.waypoints = wps;
  c.route.lookahead_m = 1.0;
  c.gnss.enabled = true;
  c.gnss.nav_path = gnssAsset("gnss/ELKO00USA_R_20182100000_01D_MN.rnx");
  c.gnss.start_gps_s = test::kElkoNoonGps;
  c.gnss.truth_log = std::make_shared<GnssTruthLog>();
  SimRun r;
  r.log = c.gnss.truth_log;
  Simulator sim(c);
  std::vector<Measurement> batch;
  while (sim.next(batch)) {
    for (auto& m : batch)
      if (auto* e = std::get_if<GnssEpoch>(&m)) r.epochs.push_back(*e);
    batch.clear();
  }
  return r;
}

struct Errors {
  std::vector<double> h, v;  // horizontal / vertical error per epoch, m
  double rms(const std::vector<double>& x) const {
    double s = 0;
    for (double e : x) s += e * e;
    return x.empty() ? 0 : std::sqrt(s / x.size());
  }
  double pct95h() const {
    std::vector<double> s = h;
    std::sort(s.begin(), s.end());
    return s.empty() ? 0 : s[std::min(s.size() - 1, static_cast<std::size_t>(0.95 * s.size()))];
  }
  void add(const Eigen::Vector3d& est, const Eigen::Vector3d& truth) {
    const Eigen::Vector3d d = gnss::ecefToEnu(est, truth);
    h.push_back(std::hypot(d.x(), d.y()));
    v.push_back(std::abs(d.z()));
  }
};

// Our SPP on the exported files; key = round(tow * 1000).
std::map<long, gnss::SppResult> ourSpp(const std::string& obs, const std::string& nav) {
  const gnss::ObsData o = gnss::readRinexObs(obs);
  const gnss::NavData n = gnss::readRinexNav(nav);
  gnss::SppOptions opt;
  opt.elevation_mask_deg = 10;
  std::map<long, gnss::SppResult> out;
  for (const auto& e : o.epochs) {
    const gnss::SppResult r = gnss::solveSpp(e, n, opt);
    if (r.valid) out[std::lround(std::fmod(e.gps_time_s, 604800.0) * 1e3)] = r;
  }
  return out;
}

std::map<long, Eigen::Vector3d> rtklibSpp(const std::string& dir, const std::string& obs,
                                          const std::string& nav) {
  const std::string conf = dir + "/rtk.conf", pos = dir + "/rtk.pos";
  std::ofstream(conf) << "pos1-posmode =single\npos1-elmask =10\npos1-ionoopt =brdc\n"
                         "pos1-tropopt =saas\npos1-sateph =brdc\npos1-navsys =41\n"
                         "out-solformat =xyz\nout-timeform =tow\n";
  const std::string cmd = "rnx2rtkp -k " + conf + " -o " + pos + " " + obs + " " + nav + " > /dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::map<long, Eigen::Vector3d> out;
  std::ifstream p(pos);
  for (std::string line; std::getline(p, line);) {
    if (line.empty() || line[0] == '%') continue;
    std::istringstream ss(line);
    int week = 0;
    double tow = 0;
    Eigen::Vector3d x;
    ss >> week >> tow >> x.x() >> x.y() >> x.z();
    out[std::lround(tow * 1e3)] = x;
  }
  return out;
}

void printSky(const char* name, const SimRun& r) {
  double los = 0, nlos = 0, blocked = 0, tracked = 0;
  for (const auto& e : r.log->epochs)
    for (const auto& s : e.sats) {
      los += s.path == SignalPath::LOS;
      nlos += s.path == SignalPath::NLOS;
      blocked += s.path == SignalPath::Blocked;
      tracked += s.tracked;
    }
  const double n = std::max<double>(1, r.log->epochs.size());
  std::printf("%s: %zu epochs; per epoch above the 10 deg mask: LOS %.1f, NLOS %.1f, blocked %.1f, "
              "tracked %.1f\n", name, r.log->epochs.size(), los / n, nlos / n, blocked / n, tracked / n);
}

std::string exportRun(const SimRun& r, const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::create_directories(dir);
  writeGnssObs((dir / "obs.rnx").string(), r.epochs, r.log->approx_pos_ecef_m, 1.0);
  writeGnssNav((dir / "nav.rnx").string(), *r.log);
  writeGnssTruthCsv((dir / "truth.csv").string(), *r.log);
  writeGnssSatellitesCsv((dir / "satellites.csv").string(), *r.log);
  return dir.string();
}

std::map<long, Eigen::Vector3d> truthByTow(const SimRun& r) {
  std::map<long, Eigen::Vector3d> t;
  for (const auto& e : r.log->epochs) t[std::lround(std::fmod(e.gps_time_s, 604800.0) * 1e3)] = e.pos_ecef_m;
  return t;
}

bool haveRnx2rtkp() { return std::system("command -v rnx2rtkp > /dev/null 2>&1") == 0; }

TEST(GnssRtklib, OpenSkyRecordingAgreesWithRtklibAndTruth) {
  if (!haveRnx2rtkp()) GTEST_SKIP() << "rnx2rtkp (Debian package rtklib) not installed";
  const SimRun r = drive({{45, 0, 1.2, 0}, {45, 30, 1.2, 0}}, 0, 0, 0, 60);
  ASSERT_EQ(r.epochs.size(), 61u);
  printSky("open sky", r);
  const std::string dir = exportRun(r, "gf_gnss_rtklib_open");
  const auto rtk = rtklibSpp(dir, dir + "/obs.rnx", dir + "/nav.rnx");
  const auto ours = ourSpp(dir + "/obs.rnx", dir + "/nav.rnx");
  const auto truth = truthByTow(r);
  ASSERT_GE(rtk.size(), 55u);
  ASSERT_GE(ours.size(), 55u);
  Errors e_rtk, e_ours;
  double d2 = 0;
  int n = 0;
  for (const auto& [tow, x] : rtk) {
    const auto t = truth.find(tow);
    const auto o = ours.find(tow);
    if (t == truth.end() || o == ours.end()) continue;
    e_rtk.add(x, t->second);
    e_ours.add(o->second.pos_ecef_m, t->second);
    d2 += (o->second.pos_ecef_m - x).squaredNorm();
    ++n;
  }
  ASSERT_GE(n, 55);
  const double ours_vs_rtk = std::sqrt(d2 / n);
  std::printf("open sky: RTKLIB vs truth horizontal RMS %.2f m (95%% %.2f m), vertical RMS %.2f m; "
              "ours vs truth horizontal RMS %.2f m, vertical RMS %.2f m; ours vs RTKLIB 3-D RMS %.3f m\n",
              e_rtk.rms(e_rtk.h), e_rtk.pct95h(), e_rtk.rms(e_rtk.v), e_ours.rms(e_ours.h),
              e_ours.rms(e_ours.v), ours_vs_rtk);
  EXPECT_LT(e_rtk.pct95h(), 5.0);
  EXPECT_LT(ours_vs_rtk, 1.0);
}

TEST(GnssRtklib, TreeAvenueGivesNlosAndLargerErrors) {
  const SimRun r = drive({{48, -20, 1.0, 0}}, -2, -20, 0, 40);
  printSky("tree avenue", r);
  int nlos = 0;
  for (const auto& e : r.log->epochs)
    for (const auto& s : e.sats) nlos += s.path == SignalPath::NLOS && s.tracked && s.extra_delay_m > 0;
  EXPECT_GT(nlos, 3 * static_cast<int>(r.log->epochs.size()));
  const std::string dir = exportRun(r, "gf_gnss_tree");
  const auto ours = ourSpp(dir + "/obs.rnx", dir + "/nav.rnx");
  const auto truth = truthByTow(r);
  Errors e;
  for (const auto& [tow, s] : ours) e.add(s.pos_ecef_m, truth.at(tow));
  std::printf("tree avenue: our SPP %zu/%zu epochs, horizontal RMS %.2f m, vertical RMS %.2f m\n",
              ours.size(), r.epochs.size(), e.rms(e.h), e.rms(e.v));
  EXPECT_GT(e.rms(e.h) + e.rms(e.v), 2.0);  // NLOS delays are not modelled by the SPP
}

}  // namespace
}  // namespace gf::sim
