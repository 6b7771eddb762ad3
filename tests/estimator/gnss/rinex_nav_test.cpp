#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "estimator/gnss/gnss_time.hpp"
#include "estimator/gnss/rinex_nav.hpp"
#include "tests/estimator/gnss/gnss_test_data.hpp"

namespace gf::gnss {
namespace {

// A RINEX 2.11 GPS navigation file with one record (values from a real broadcast message).
const char* kNav211 =
    "     2.11           N: GPS NAV DATA                         RINEX VERSION / TYPE\n"
    "    0.1118D-07  0.7451D-08 -0.5960D-07 -0.5960D-07          ION ALPHA\n"
    "    0.9011D+05  0.0000D+00 -0.1966D+06 -0.6554D+05          ION BETA\n"
    "    18                                                      LEAP SECONDS\n"
    "                                                            END OF HEADER\n"
    " 2 18  7 28 22  0  0.0 0.445288605988D-04-0.113686837722D-10 0.000000000000D+00\n"
    "    0.520000000000D+02-0.104375000000D+03 0.483948729836D-08-0.198238709369D+01\n"
    "   -0.514462590218D-05 0.179613517830D-01 0.324286520481D-05 0.515378565216D+04\n"
    "    0.597600000000D+06 0.325962901115D-06 0.246775273302D+01 0.670552253723D-07\n"
    "    0.951161288074D+00 0.305375000000D+03-0.184316386601D+01-0.812712424163D-08\n"
    "   -0.992898501065D-10 0.100000000000D+01 0.201100000000D+04 0.000000000000D+00\n"
    "    0.200000000000D+01 0.000000000000D+00-0.204890966415D-07 0.520000000000D+02\n"
    "    0.590418000000D+06 0.400000000000D+01\n";

TEST(RinexNav, ReadsRinex211GpsWithIonoAndLeap) {
  std::istringstream in(kNav211);
  const NavData nav = readRinexNav(in, "test.18n");
  ASSERT_EQ(nav.kepler.size(), 1u);
  EXPECT_TRUE(nav.iono_gps.valid);
  EXPECT_DOUBLE_EQ(nav.iono_gps.alpha[0], 0.1118e-7);
  EXPECT_DOUBLE_EQ(nav.iono_gps.beta[2], -0.1966e6);
  EXPECT_EQ(nav.leap_seconds, 18);
  const KeplerEphemeris& e = nav.kepler[0];
  EXPECT_EQ(e.prn, 2);
  EXPECT_EQ(e.sys, GnssSystem::GPS);
  EXPECT_DOUBLE_EQ(e.sqrt_a, 0.515378565216e4);
  EXPECT_DOUBLE_EQ(e.toc_s, calendarToGpsSeconds({2018, 7, 28, 22, 0, 0.0}));
  EXPECT_DOUBLE_EQ(e.toe_s, fromWeekTow(2011, 597600.0));
  EXPECT_EQ(e.iode, 52);
  EXPECT_EQ(e.iodc, 52);
  EXPECT_DOUBLE_EQ(e.tgd_s, -0.204890966415e-7);
}

TEST(RinexNav, ReadsRealRinex304MixedFile) {
  const std::string path = test::sharedGnssFile("SEPT078M.21P");
  GF_REQUIRE_FILE(path);
  const NavData nav = readRinexNav(path);
  EXPECT_EQ(nav.leap_seconds, 18);
  ASSERT_TRUE(nav.iono_gps.valid);
  EXPECT_DOUBLE_EQ(nav.iono_gps.alpha[1], 0.7451e-8);
  EXPECT_DOUBLE_EQ(nav.iono_gps.beta[0], 0.9011e5);
  int gps = 0, gal = 0, qzs = 0;
  for (const auto& e : nav.kepler) {
    gps += e.sys == GnssSystem::GPS, gal += e.sys == GnssSystem::Galileo, qzs += e.sys == GnssSystem::QZSS;
    EXPECT_GT(e.sqrt_a, 5000.0);
    EXPECT_LT(std::abs(e.toe_s - e.toc_s), 7200.0 + 1.0);
  }
  EXPECT_GT(gps, 20);
  EXPECT_GT(gal, 15);
  EXPECT_GT(qzs, 2);
}

TEST(RinexNav, ReadsShippedMixedFileWithBeidouAndGlonass) {
  const std::string path = test::assetGnssFile("ELKO00USA_R_20182100000_01D_MN.rnx");
  GF_REQUIRE_FILE(path);
  const NavData nav = readRinexNav(path);
  std::set<int> gps, bds;
  for (const auto& e : nav.kepler) {
    if (e.sys == GnssSystem::GPS) gps.insert(e.prn);
    if (e.sys == GnssSystem::BeiDou) bds.insert(e.prn);
  }
  EXPECT_EQ(gps.size(), 32u);
  EXPECT_EQ(bds.size(), 13u);
  std::set<int> glo;
  for (const auto& g : nav.glonass) glo.insert(g.prn);
  EXPECT_EQ(glo.size(), 24u);
  EXPECT_GT(nav.glonass.front().pos_m.norm(), 25.0e6);  // GLONASS orbit radius ~25,500 km
}

TEST(RinexNav, RejectsMalformedRecordsWithFileAndLine) {
  std::string bad = kNav211;
  bad.replace(bad.find("0.515378565216D+04"), 18, "0.5153785652xxD+04");
  std::istringstream in(bad);
  try {
    readRinexNav(in, "bad.18n");
    FAIL() << "no exception";
  } catch (const RinexError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.18n:8:"), std::string::npos) << e.what();
  }
  std::string truncated = kNav211;
  truncated.resize(truncated.find("    0.200000000000D+01"));
  std::istringstream in2(truncated);
  EXPECT_THROW(readRinexNav(in2, "short.18n"), RinexError);
  std::istringstream in3("     3.04           O                   M                   RINEX VERSION / TYPE\n");
  EXPECT_THROW(readRinexNav(in3, "obs.21o"), RinexError);
  std::istringstream gz(std::string("\x1f\x8b\x08\x00", 4));
  EXPECT_THROW(readRinexNav(gz, "x.gz"), RinexError);
  EXPECT_THROW(readRinexNav("/nonexistent/file.nav"), RinexError);
}

TEST(RinexNav, WriterRoundTripIsIdentical) {
  const std::string path = test::assetGnssFile("ELKO00USA_R_20182100000_01D_MN.rnx");
  GF_REQUIRE_FILE(path);
  const NavData a = readRinexNav(path);
  std::ostringstream out1;
  writeRinexNav(out1, a);
  std::istringstream in(out1.str());
  const NavData b = readRinexNav(in, "roundtrip.rnx");
  ASSERT_EQ(a.kepler.size(), b.kepler.size());
  ASSERT_EQ(a.glonass.size(), b.glonass.size());
  for (std::size_t i = 0; i < a.kepler.size(); ++i) {
    EXPECT_EQ(a.kepler[i].prn, b.kepler[i].prn);
    EXPECT_DOUBLE_EQ(a.kepler[i].toe_s, b.kepler[i].toe_s);
    EXPECT_DOUBLE_EQ(a.kepler[i].toc_s, b.kepler[i].toc_s);
    EXPECT_DOUBLE_EQ(a.kepler[i].m0, b.kepler[i].m0);
    EXPECT_DOUBLE_EQ(a.kepler[i].tgd2_s, b.kepler[i].tgd2_s);
  }
  EXPECT_EQ(b.leap_seconds, a.leap_seconds);
  EXPECT_EQ(b.iono_gps.alpha, a.iono_gps.alpha);
  std::ostringstream out2;
  writeRinexNav(out2, b);
  EXPECT_EQ(out1.str(), out2.str());
}

}  // namespace
}  // namespace gf::gnss
