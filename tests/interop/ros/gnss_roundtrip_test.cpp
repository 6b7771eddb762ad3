// GNSS in gnss_comm messages: pseudoranges and ephemerides survive export -> bag -> import.
#include <cmath>
#include <variant>

#include <gtest/gtest.h>

#include "estimator/gnss/rinex_nav.hpp"
#include "interop/ros/bag_import.hpp"
#include "interop/ros/gnss_convert.hpp"
#include "interop/ros/gnss_export.hpp"
#include "test_bags.hpp"

namespace gf::ros_interop {
namespace {

const std::string kNavFile = std::string(GF_TEST_DATA_DIR) + "/assets/gnss/ELKO00USA_R_20182100000_01D_MN.rnx";

GnssEpoch epochAt(TimeNs t_ns, double gps_s, int k) {
  GnssEpoch e;
  e.t_ns = t_ns;
  e.gps_time_s = gps_s;
  const GnssSystem systems[] = {GnssSystem::GPS, GnssSystem::Galileo, GnssSystem::BeiDou, GnssSystem::GLONASS};
  for (int i = 0; i < 4; ++i) {
    GnssObservation o;
    o.sys = systems[i];
    o.prn = 3 + i + k % 2;
    o.pseudorange_m = 2.1e7 + 1234.56789 * i + 0.1 * k;
    o.doppler_hz = -1234.5 + i;
    o.cn0_dbhz = 42.25;
    o.pr_std_m = 1.5;
    o.dopp_std_hz = 0.25;
    o.frequency_hz = 1575.42e6;
    e.obs.push_back(o);
  }
  return e;
}

TEST(GnssConvert, SatelliteNumbersFollowGnssComm) {
  EXPECT_EQ(satNumber(GnssSystem::GPS, 32), 32u);
  EXPECT_EQ(satNumber(GnssSystem::GLONASS, 1), 33u);
  EXPECT_EQ(satNumber(GnssSystem::Galileo, 1), 60u);
  EXPECT_EQ(satNumber(GnssSystem::BeiDou, 1), 98u);
  EXPECT_EQ(satNumber(GnssSystem::BeiDou, 63), 160u);
  EXPECT_EQ(satNumber(GnssSystem::QZSS, 1), 0u);
  EXPECT_EQ(satNumber(GnssSystem::GPS, 33), 0u);
  for (unsigned n = 1; n <= 160; ++n) {
    GnssSystem s;
    int prn;
    satFromNumber(n, s, prn);
    EXPECT_EQ(satNumber(s, prn), n);
  }
  GnssSystem s;
  int prn;
  EXPECT_THROW(satFromNumber(161, s, prn), std::invalid_argument);
}

TEST(GnssConvert, EphemeridesRoundTrip) {
  const gnss::NavData nav = gnss::readRinexNav(kNavFile);
  ASSERT_FALSE(nav.kepler.empty());
  std::size_t n = 0;
  for (const gnss::KeplerEphemeris& e : nav.kepler) {
    if (satNumber(e.sys, e.prn) == 0) continue;
    const gnss::KeplerEphemeris b = fromEphemMsg(toEphemMsg(e));
    EXPECT_EQ(b.sys, e.sys);
    EXPECT_EQ(b.prn, e.prn);
    EXPECT_EQ(b.toe_s, e.toe_s);
    EXPECT_EQ(b.toc_s, e.toc_s);
    EXPECT_NEAR(b.sqrt_a, e.sqrt_a, 1e-12 * e.sqrt_a);  // A = sqrt_a^2 in gnss_comm
    EXPECT_EQ(b.e, e.e);
    EXPECT_EQ(b.m0, e.m0);
    EXPECT_EQ(b.omega, e.omega);
    EXPECT_EQ(b.omega0, e.omega0);
    EXPECT_EQ(b.af0, e.af0);
    EXPECT_EQ(b.af1, e.af1);
    EXPECT_EQ(b.tgd_s, e.tgd_s);
    EXPECT_EQ(b.iode, e.iode);
    EXPECT_EQ(b.week, e.week);
    ++n;
  }
  EXPECT_GT(n, 10u);
  for (const gnss::GlonassEphemeris& g : nav.glonass) {
    const gnss::GlonassEphemeris b = fromGloEphemMsg(toGloEphemMsg(g));
    EXPECT_EQ(b.prn, g.prn);
    EXPECT_EQ(b.pos_m, g.pos_m);
    EXPECT_EQ(b.tau_n_s, g.tau_n_s);
    EXPECT_EQ(b.freq_num, g.freq_num);
  }
}

TEST(GnssBag, PseudorangesAndEphemeridesRoundTripThroughABag) {
  const std::string dir = testing::tempDir("gnss");
  const Calibration c = testing::smallCalibration();
  const gnss::NavData nav = gnss::readRinexNav(kNavFile);
  const double gps0 = 1216e3 * 1000.0 + 0.25;  // an arbitrary GPS time, s
  std::vector<GnssEpoch> epochs;
  {
    rosbag::Bag bag(dir + "/g.bag", rosbag::bagmode::Write);
    bag.write("/camera/imu", ros::TIME_MIN, toImuMsg(ImuSample{0, {}, {0, 0, 9.8}}, c, "imu"));
    bag.write("/odom", ros::TIME_MIN, toOdomMsg(WheelSample{}, c));
    bag.write("/camera/color/image_raw", ros::TIME_MIN, testing::colorMsg(0, c));
    bag.write("/camera/aligned_depth_to_color/image_raw", ros::TIME_MIN, testing::depthMsg(0, c));
    GnssExportInfo info;
    writeGnssNav(nav, bag, BagTopics{}, info);
    for (int k = 0; k < 5; ++k) {
      epochs.push_back(epochAt(TimeNs(k + 1) * 1000000000, gps0 + k, k));
      writeGnssEpoch(epochs.back(), bag, BagTopics{}, info);
    }
    EXPECT_EQ(info.meas, 5u);
    EXPECT_DOUBLE_EQ(info.gnss_local_time_diff_s, kGpsEpochUnixS + gps0 - 1.0);
    EXPECT_EQ(info.iono_msgs, nav.iono_gps.valid ? 1u : 0u);
  }
  BagReader r(dir + "/g.bag", c);
  std::vector<GnssEpoch> got;
  Measurement m;
  while (r.next(m))
    if (const auto* g = std::get_if<GnssEpoch>(&m)) got.push_back(*g);
  ASSERT_EQ(got.size(), epochs.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].t_ns, epochs[k].t_ns);
    EXPECT_EQ(got[k].gps_time_s, epochs[k].gps_time_s);
    ASSERT_EQ(got[k].obs.size(), epochs[k].obs.size());
    for (std::size_t i = 0; i < got[k].obs.size(); ++i) {
      EXPECT_EQ(got[k].obs[i].sys, epochs[k].obs[i].sys);
      EXPECT_EQ(got[k].obs[i].prn, epochs[k].obs[i].prn);
      EXPECT_EQ(got[k].obs[i].pseudorange_m, epochs[k].obs[i].pseudorange_m);
      EXPECT_EQ(got[k].obs[i].doppler_hz, epochs[k].obs[i].doppler_hz);
      EXPECT_EQ(got[k].obs[i].pr_std_m, epochs[k].obs[i].pr_std_m);
    }
  }
  EXPECT_EQ(got[0].obs[0].lock_count, 1);
  EXPECT_EQ(got[2].obs[0].lock_count, 1);  // prn alternates every epoch: lock restarts
  const gnss::NavData& back = r.navData();
  std::size_t numbered = 0;
  for (const auto& e : nav.kepler) numbered += satNumber(e.sys, e.prn) != 0;
  EXPECT_EQ(back.kepler.size(), numbered);
  EXPECT_EQ(back.glonass.size(), nav.glonass.size());
  EXPECT_EQ(back.iono_gps.valid, nav.iono_gps.valid);
  if (nav.iono_gps.valid) {
    EXPECT_EQ(back.iono_gps.alpha, nav.iono_gps.alpha);
  }
}

}  // namespace
}  // namespace gf::ros_interop
