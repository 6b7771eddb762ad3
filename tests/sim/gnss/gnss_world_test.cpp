// GNSS in the MuJoCo world: the campus world (load time, geodetic origin), ray casting
// (roof blocks, tree crowns give NLOS), the simulator's GNSS stream, RINEX export read back
// by our reader, and the dataset round trip of the epochs.
#include <chrono>
#include <filesystem>

#include <gtest/gtest.h>

#include "estimator/gnss/rinex_obs.hpp"
#include "estimator/io/dataset_reader.hpp"
#include "sim/dataset/dataset_writer.hpp"
#include "sim/gnss/gnss_export.hpp"
#include "sim/gnss/gnss_sensor.hpp"
#include "sim/simulator.hpp"
#include "sim/world/scene_loader.hpp"
#include "tests/sim/gnss/gnss_test_util.hpp"

namespace gf::sim {
namespace {

namespace fs = std::filesystem;
using test::gnssAsset;

SimConfig campusConfig(double duration_s, double x, double y, double yaw_deg = 0) {
  SimConfig c;
  c.world_path = gnssAsset("worlds/campus.xml");
  c.robot_path = gnssAsset("robot/robot.xml");
  c.duration_s = duration_s;
  c.seed = 3;
  c.camera.enabled = false;
  c.start = {x, y, yaw_deg};
  c.route.commands.push_back({0, duration_s, 0.0, 0.0});  // stand still
  c.gnss.enabled = true;
  c.gnss.nav_path = gnssAsset("gnss/ELKO00USA_R_20182100000_01D_MN.rnx");
  c.gnss.start_gps_s = test::kElkoNoonGps;
  c.gnss.truth_log = std::make_shared<GnssTruthLog>();
  return c;
}

std::vector<GnssEpoch> gnssOf(Simulator& sim) {
  std::vector<GnssEpoch> out;
  std::vector<Measurement> batch;
  while (sim.next(batch)) {
    for (auto& m : batch)
      if (auto* e = std::get_if<GnssEpoch>(&m)) out.push_back(*e);
    batch.clear();
  }
  return out;
}

TEST(CampusWorld, LoadsFastWithAGeodeticOrigin) {
  const auto t0 = std::chrono::steady_clock::now();
  ModelPtr m = loadScene(gnssAsset("worlds/campus.xml"), gnssAsset("robot/robot.xml"));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(s, 2.0);
  GnssSimConfig g;
  ASSERT_TRUE(readGeodeticOrigin(m.get(), g));
  EXPECT_NEAR(g.origin_lat_deg, 40.8324, 1e-9);
  EXPECT_NEAR(g.origin_lon_deg, -115.7631, 1e-9);
  EXPECT_NEAR(g.origin_height_m, 1600, 1e-9);
  EXPECT_GE(SkyRayCaster(m.get(), -1, g.nlos_prefixes).nlosGeomCount(), 18);
}

TEST(CampusWorld, RoofBlocksCrownsGiveNlosLawnIsOpen) {
  ModelPtr m = loadScene(gnssAsset("worlds/campus.xml"), gnssAsset("robot/robot.xml"));
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const int base = mj_name2id(m.get(), mjOBJ_BODY, "base");
  SkyRayCaster rays(m.get(), base, GnssSimConfig().nlos_prefixes);
  const Eigen::Vector3d up(0, 0, 1), low_east = Eigen::Vector3d(1, 0, 0.3).normalized();
  EXPECT_EQ(rays.cast(m.get(), d.get(), {78, 0, 0.5}, up).path, SignalPath::Blocked);   // hall
  const SkyRay tree = rays.cast(m.get(), d.get(), {20, -20, 0.5}, up);                  // avenue
  EXPECT_EQ(tree.path, SignalPath::NLOS);
  EXPECT_GE(tree.nlos_crossings, 1);
  EXPECT_EQ(rays.cast(m.get(), d.get(), {20, 15, 0.5}, up).path, SignalPath::LOS);      // lawn
  EXPECT_EQ(rays.cast(m.get(), d.get(), {60, 0, 0.5}, low_east).path, SignalPath::Blocked);
}

// Cost of the sky test: rays over the upper hemisphere from under the tree avenue (worst
// case: crowns crossed). Printed, not checked (machine dependent).
TEST(CampusWorld, RayCastingCostPerEpoch) {
  ModelPtr m = loadScene(gnssAsset("worlds/campus.xml"), gnssAsset("robot/robot.xml"));
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  SkyRayCaster rays(m.get(), mj_name2id(m.get(), mjOBJ_BODY, "base"), GnssSimConfig().nlos_prefixes);
  int nlos = 0, n = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int el = 10; el < 90; el += 10)
    for (int az = 0; az < 360; az += 15, ++n) {
      const double e = el * M_PI / 180, a = az * M_PI / 180;
      const Eigen::Vector3d dir(std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), std::sin(e));
      nlos += rays.cast(m.get(), d.get(), {20, -20, 0.53}, dir).path == SignalPath::NLOS;
    }
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / n;
  std::printf("ray casting (campus, %d geoms): %.1f us per satellite ray under the crowns, "
              "%.0f us per epoch of 20 satellites; %d of %d rays NLOS\n", m->ngeom, us, 20 * us, nlos, n);
  EXPECT_GT(nlos, n / 3);
}

TEST(SimulatedGnss, EpochsAtOneHzWithTruthAndNoSignalIndoors) {
  Simulator open(campusConfig(4.0, 20, 15));
  const std::vector<GnssEpoch> e = gnssOf(open);
  ASSERT_EQ(e.size(), 5u);  // t = 0, 1, 2, 3, 4 s
  for (std::size_t k = 0; k < e.size(); ++k) {
    EXPECT_EQ(e[k].t_ns, static_cast<TimeNs>(k) * 1000000000LL);
    EXPECT_DOUBLE_EQ(e[k].gps_time_s, test::kElkoNoonGps + k);
    EXPECT_GE(e[k].obs.size(), 12u);
  }
  SimConfig hall_cfg = campusConfig(2.0, 78, 0);
  Simulator hall(hall_cfg);
  for (const GnssEpoch& x : gnssOf(hall)) EXPECT_TRUE(x.obs.empty());
  ASSERT_EQ(hall_cfg.gnss.truth_log->epochs.size(), 3u);
  for (const auto& s : hall_cfg.gnss.truth_log->epochs[0].sats) EXPECT_EQ(s.path, SignalPath::Blocked);
}

TEST(SimulatedGnss, RinexExportReadsBackWithOurReader) {
  SimConfig cfg = campusConfig(3.0, 20, -20);  // under the crowns: NLOS signals
  Simulator sim(cfg);
  const std::vector<GnssEpoch> e = gnssOf(sim);
  const fs::path dir = fs::path(::testing::TempDir()) / "gf_gnss_rinex";
  fs::create_directories(dir);
  writeGnssObs((dir / "obs.rnx").string(), e, cfg.gnss.truth_log->approx_pos_ecef_m, 1.0);
  writeGnssNav((dir / "nav.rnx").string(), *cfg.gnss.truth_log);
  const gnss::ObsData obs = gnss::readRinexObs((dir / "obs.rnx").string());
  ASSERT_EQ(obs.epochs.size(), e.size());
  int nlos = 0;
  for (const auto& s : cfg.gnss.truth_log->epochs[0].sats) nlos += s.path == SignalPath::NLOS;
  EXPECT_GE(nlos, 3);
  for (std::size_t k = 0; k < e.size(); ++k) {
    EXPECT_NEAR(obs.epochs[k].gps_time_s, e[k].gps_time_s, 1e-6);
    ASSERT_EQ(obs.epochs[k].obs.size(), e[k].obs.size());
    for (std::size_t i = 0; i < e[k].obs.size(); ++i) {
      EXPECT_EQ(obs.epochs[k].obs[i].prn, e[k].obs[i].prn);
      EXPECT_NEAR(obs.epochs[k].obs[i].pseudorange_m, e[k].obs[i].pseudorange_m, 1e-3);
      EXPECT_NEAR(obs.epochs[k].obs[i].doppler_hz, e[k].obs[i].doppler_hz, 1e-3);
      EXPECT_NEAR(obs.epochs[k].obs[i].cn0_dbhz, e[k].obs[i].cn0_dbhz, 1e-3);
    }
  }
  const gnss::NavData nav = gnss::readRinexNav((dir / "nav.rnx").string());
  EXPECT_EQ(nav.kepler.size(), cfg.gnss.truth_log->nav.kepler.size());
}

TEST(SimulatedGnss, DatasetRoundTripIsBitExact) {
  SimConfig cfg = campusConfig(2.0, 20, -20);
  cfg.imu.enabled = cfg.wheel.enabled = false;
  Simulator sim(cfg);
  const std::vector<GnssEpoch> e = gnssOf(sim);
  const fs::path dir = fs::path(::testing::TempDir()) / "gf_gnss_dataset";
  fs::remove_all(dir);
  {
    DatasetWriter w(dir.string(), sim.calibration());
    for (const auto& x : e) w.write(x);
    w.writeGnssTruth(*cfg.gnss.truth_log);
    w.finish();
  }
  for (const char* f : {"gnss/obs.rnx", "gnss/nav.rnx", "gnss/truth.csv", "gnss/satellites.csv"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  DatasetReader r(dir.string());
  ASSERT_EQ(r.count(), e.size());
  Measurement m;
  for (const auto& want : e) {
    ASSERT_TRUE(r.next(m));
    const auto* got = std::get_if<GnssEpoch>(&m);
    ASSERT_NE(got, nullptr);
    EXPECT_EQ(got->t_ns, want.t_ns);
    EXPECT_EQ(got->gps_time_s, want.gps_time_s);
    ASSERT_EQ(got->obs.size(), want.obs.size());
    for (std::size_t i = 0; i < want.obs.size(); ++i) {
      EXPECT_EQ(got->obs[i].pseudorange_m, want.obs[i].pseudorange_m);
      EXPECT_EQ(got->obs[i].doppler_hz, want.obs[i].doppler_hz);
      EXPECT_EQ(got->obs[i].pr_std_m, want.obs[i].pr_std_m);
      EXPECT_EQ(got->obs[i].lock_count, want.obs[i].lock_count);
    }
  }
  EXPECT_FALSE(r.next(m));
}

}  // namespace
}  // namespace gf::sim
