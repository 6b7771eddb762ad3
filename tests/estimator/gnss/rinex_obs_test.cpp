#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "estimator/gnss/gnss_time.hpp"
#include "estimator/gnss/rinex_obs.hpp"
#include "tests/estimator/gnss/gnss_test_data.hpp"

namespace gf::gnss {
namespace {

const GnssObservation* find(const GnssEpoch& e, GnssSystem s, int prn) {
  for (const auto& o : e.obs)
    if (o.sys == s && o.prn == prn) return &o;
  return nullptr;
}

TEST(RinexObs, ReadsRealRinex304) {
  const std::string path = test::sharedGnssFile("SEPT078M1.21O");
  GF_REQUIRE_FILE(path);
  const ObsData d = readRinexObs(path);
  EXPECT_EQ(d.header.marker_name, "SEPT");
  EXPECT_NEAR(d.header.approx_pos_ecef_m.x(), -3962108.4557, 1e-6);
  EXPECT_EQ(d.header.obs_types.at('G').size(), 14u);
  ASSERT_EQ(d.epochs.size(), 60u);
  const GnssEpoch& e0 = d.epochs.front();
  EXPECT_DOUBLE_EQ(e0.gps_time_s, fromWeekTow(2149, 475200.0));
  EXPECT_EQ(e0.t_ns, toNs(e0.gps_time_s));
  EXPECT_EQ(e0.obs.size(), 23u);
  const GnssObservation* e01 = find(e0, GnssSystem::Galileo, 1);
  ASSERT_NE(e01, nullptr);
  EXPECT_DOUBLE_EQ(e01->pseudorange_m, 27530612.397);
  EXPECT_DOUBLE_EQ(e01->cn0_dbhz, 35.844);
  EXPECT_EQ(e01->lock_count, 1);
  EXPECT_EQ(find(d.epochs[10], GnssSystem::Galileo, 1)->lock_count, 11);
  EXPECT_DOUBLE_EQ(d.epochs.back().gps_time_s - e0.gps_time_s, 59.0);
}

TEST(RinexObs, GalileoC1XIsUsedWhenC1CIsAbsent) {
  const std::string path = test::sharedGnssFile("3034078M1.21O");
  GF_REQUIRE_FILE(path);
  const ObsData d = readRinexObs(path);
  ASSERT_EQ(d.epochs.size(), 60u);
  const GnssObservation* e01 = find(d.epochs.front(), GnssSystem::Galileo, 1);
  ASSERT_NE(e01, nullptr);
  EXPECT_DOUBLE_EQ(e01->pseudorange_m, 27665789.734);
  EXPECT_DOUBLE_EQ(e01->cn0_dbhz, 38.6);
  const GnssObservation* g17 = find(d.epochs.front(), GnssSystem::GPS, 17);
  ASSERT_NE(g17, nullptr);
  EXPECT_DOUBLE_EQ(g17->pseudorange_m, 20347196.273);
}

// RINEX 2.11: 7 observation types (two lines per satellite), 13 satellites (two list lines).
std::string rinex211() {
  std::string s =
      "     2.11           OBSERVATION DATA    M (MIXED)           RINEX VERSION / TYPE\n"
      "TEST                                                        MARKER NAME\n"
      "     7    L1    C1    P1    D1    S1    L2    P2            # / TYPES OF OBSERV\n"
      "  2021     3    19    12     0    0.0000000     GPS         TIME OF FIRST OBS\n"
      "                                                            END OF HEADER\n"
      " 21  3 19 12  0  0.0000000  0 13G01G02G03G04G05G06G07G08G09G10G11G12\n"
      "                                G13\n";
  for (int i = 1; i <= 13; ++i) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%14.3f  %14.3f  %14.3f  %14.3f  %14.3f  \n%14.3f  %14.3f  \n",
                  1.1e8 + i, 2.0e7 + i * 1000.0 + 0.125, 2.0e7 + i * 1000.0 + 0.5, -1234.5 + i, 40.0 + i,
                  8.6e7 + i, 2.0e7 + i * 1000.0 + 0.75);
    s += buf;
  }
  return s;
}

TEST(RinexObs, ReadsRinex211WithContinuationLines) {
  std::istringstream in(rinex211());
  const ObsData d = readRinexObs(in, "test.21o");
  ASSERT_EQ(d.epochs.size(), 1u);
  ASSERT_EQ(d.epochs[0].obs.size(), 13u);
  const GnssObservation& o = d.epochs[0].obs[12];
  EXPECT_EQ(o.prn, 13);
  EXPECT_EQ(o.sys, GnssSystem::GPS);
  EXPECT_DOUBLE_EQ(o.pseudorange_m, 2.0e7 + 13000.125);  // C1 preferred over P1
  EXPECT_DOUBLE_EQ(o.doppler_hz, -1221.5);
  EXPECT_DOUBLE_EQ(o.cn0_dbhz, 53.0);
  EXPECT_DOUBLE_EQ(d.epochs[0].gps_time_s, fromWeekTow(2149, 475200.0));
}

TEST(RinexObs, RejectsMalformedInputWithFileAndLine) {
  std::string bad = rinex211();
  bad.replace(bad.find("20002000.125"), 12, "2000x000.125");  // satellite 2, line 10
  std::istringstream in(bad);
  try {
    readRinexObs(in, "bad.21o");
    FAIL() << "no exception";
  } catch (const RinexError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.21o:10:"), std::string::npos) << e.what();
  }
  std::string bad_epoch = rinex211();
  bad_epoch.replace(bad_epoch.find(" 21  3 19 12"), 12, " 21 13 19 12");
  std::istringstream in2(bad_epoch);
  EXPECT_THROW(readRinexObs(in2, "month.21o"), RinexError);
  std::string truncated = rinex211();
  truncated.resize(truncated.size() - 40);
  std::istringstream in3(truncated);
  EXPECT_THROW(readRinexObs(in3, "short.21o"), RinexError);
  std::istringstream nav("     3.04           N: GNSS NAV DATA    M: Mixed            RINEX VERSION / TYPE\n");
  EXPECT_THROW(readRinexObs(nav, "nav.rnx"), RinexError);
}

std::vector<GnssEpoch> syntheticEpochs() {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> pr(2.0e7, 3.8e7), dop(-4000.0, 4000.0), cn0(25.0, 50.0);
  std::vector<GnssEpoch> out;
  const double t0 = fromWeekTow(2200, 100000.0);
  for (int k = 0; k < 5; ++k) {
    GnssEpoch e;
    e.gps_time_s = t0 + k * 0.5;
    e.t_ns = toNs(e.gps_time_s);
    for (GnssSystem s : {GnssSystem::GPS, GnssSystem::Galileo, GnssSystem::BeiDou, GnssSystem::QZSS}) {
      for (int prn = 1; prn <= 3; ++prn) {
        GnssObservation o;
        o.sys = s, o.prn = prn;
        o.pseudorange_m = std::round(pr(rng) * 1e3) / 1e3;  // RINEX holds mm / mHz / 0.001 dB-Hz
        o.doppler_hz = std::round(dop(rng) * 1e3) / 1e3;
        o.cn0_dbhz = std::round(cn0(rng) * 1e3) / 1e3;
        o.frequency_hz = signalFrequencyHz(s);
        o.lock_count = k + 1;
        e.obs.push_back(o);
      }
    }
    out.push_back(e);
  }
  return out;
}

TEST(RinexObs, WriterReaderRoundTripIsIdentical) {
  const std::vector<GnssEpoch> a = syntheticEpochs();
  ObsWriteOptions opt;
  opt.approx_pos_ecef_m = {-3962108.673, 3381309.574, 3668678.638};
  opt.interval_s = 0.5;
  std::ostringstream out1;
  writeRinexObs(out1, a, opt);
  std::istringstream in(out1.str());
  const ObsData d = readRinexObs(in, "sim.obs");
  EXPECT_EQ(d.header.marker_name, "GFSIM");
  EXPECT_DOUBLE_EQ(d.header.interval_s, 0.5);
  EXPECT_EQ(d.header.obs_types.at('C'), (std::vector<std::string>{"C2I", "D2I", "S2I"}));
  ASSERT_EQ(d.epochs.size(), a.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_DOUBLE_EQ(d.epochs[k].gps_time_s, a[k].gps_time_s);
    EXPECT_EQ(d.epochs[k].t_ns, a[k].t_ns);
    ASSERT_EQ(d.epochs[k].obs.size(), a[k].obs.size());
    for (std::size_t i = 0; i < a[k].obs.size(); ++i) {
      const GnssObservation &x = a[k].obs[i], &y = d.epochs[k].obs[i];
      EXPECT_EQ(x.sys, y.sys);
      EXPECT_EQ(x.prn, y.prn);
      EXPECT_DOUBLE_EQ(x.pseudorange_m, y.pseudorange_m);
      EXPECT_DOUBLE_EQ(x.doppler_hz, y.doppler_hz);
      EXPECT_DOUBLE_EQ(x.cn0_dbhz, y.cn0_dbhz);
      EXPECT_DOUBLE_EQ(x.frequency_hz, y.frequency_hz);
      EXPECT_EQ(x.lock_count, y.lock_count);
    }
  }
  std::ostringstream out2;
  writeRinexObs(out2, d.epochs, opt);
  EXPECT_EQ(out1.str(), out2.str());
}

}  // namespace
}  // namespace gf::gnss
