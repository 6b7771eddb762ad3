// RINEX observation files as real stations write them: epoch flags 2-6 (events, header records
// inside the body, cycle-slip records), GLONASS and SBAS records, header lines in another order,
// blank fields; and the malformed cases that must still fail with file:line. Small hand-written
// files, one case each (RINEX 2.11 and 3.04 layouts).
#include <cstdio>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "estimator/gnss/rinex_obs.hpp"

namespace gf::gnss {
namespace {

std::string fmtCount(int n) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%3d\n", n);
  return buf;
}

/// A RINEX 2 observation line: values F14.3 with blank LLI and strength (16 columns each);
/// NaN leaves the field blank.
std::string obs2(std::initializer_list<double> values) {
  std::string s;
  for (double v : values) {
    char buf[32];
    if (v != v) std::snprintf(buf, sizeof buf, "%16s", "");
    else std::snprintf(buf, sizeof buf, "%14.3f  ", v);
    s += buf;
  }
  return s + "\n";
}

/// A header-style line: content in columns 1-60, the label from column 61.
std::string hl(const std::string& content, const std::string& label) {
  std::string s = content;
  s.resize(60, ' ');
  return s + label + "\n";
}

/// RINEX 2 epoch line at 2021-03-19 12:00:ss, flag, satellites (or a record count for 2-5).
std::string epoch2(int ss, int flag, const std::string& sats, int n = -1) {
  char buf[128];
  std::snprintf(buf, sizeof buf, " 21  3 19 12  0%3d.0000000  %d%3d%s\n", ss, flag,
                n >= 0 ? n : static_cast<int>(sats.size() / 3), sats.c_str());
  return buf;
}

/// An event line with a blank epoch: flag and record count only (RINEX 2 / 3 columns).
std::string event2(int flag, int n) { return std::string(28, ' ') + std::to_string(flag) + fmtCount(n); }
std::string event3(int flag, int n) { return ">" + std::string(30, ' ') + std::to_string(flag) + fmtCount(n); }

/// RINEX 3 epoch line at 2021-03-19 12:00:ss.
std::string epoch3(int ss, int flag, int n) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "> 2021 03 19 12 00%3d.0000000  %d%3d\n", ss, flag, n);
  return buf;
}

/// A RINEX 3 observation line of one satellite; NaN leaves a field blank.
std::string obs3(const std::string& sat, std::initializer_list<double> values) {
  return sat + obs2(values);
}

const std::string kTypes2 = hl("     3    C1    D1    S1", "# / TYPES OF OBSERV");

std::string header2() {
  return hl("     2.11           OBSERVATION DATA    M (MIXED)", "RINEX VERSION / TYPE") +
         hl("  2021     3    19    12     0    0.0000000     GPS", "TIME OF FIRST OBS") + kTypes2 +
         hl("GSI3034", "MARKER NAME") + hl("", "END OF HEADER");
}

ObsData read(const std::string& text, const std::string& name = "case.21o") {
  std::istringstream in(text);
  return readRinexObs(in, name);
}

double pr(const ObsData& d, std::size_t epoch, GnssSystem sys, int prn) {
  for (const auto& o : d.epochs.at(epoch).obs)
    if (o.sys == sys && o.prn == prn) return o.pseudorange_m;
  return -1;
}

TEST(RinexEvents, Flag4BlankEpochCommentAfterASplice) {
  // The GSI/RTKLIB sample's case: a COMMENT spliced in under flag 4 with a blank epoch.
  const std::string text = header2() + epoch2(0, 0, "G01G02") + obs2({2.1e7, -100, 45}) + obs2({2.2e7, 200, 44}) +
                           event2(4, 1) + hl("                    FILE SPLICED HERE", "COMMENT") +
                           epoch2(1, 0, "G01") + obs2({2.1e7 + 1, -101, 45});
  const ObsData d = read(text);
  ASSERT_EQ(d.epochs.size(), 2u);
  EXPECT_DOUBLE_EQ(pr(d, 1, GnssSystem::GPS, 1), 2.1e7 + 1);
  EXPECT_DOUBLE_EQ(d.epochs[1].gps_time_s - d.epochs[0].gps_time_s, 1.0);
}

TEST(RinexEvents, Flag4NewObservationTypesApplyFromThere) {
  const std::string text = header2() + epoch2(0, 0, "G01") + obs2({2.1e7, -100, 45}) +
                           event2(4, 1) + hl("     2    S1    C1", "# / TYPES OF OBSERV") +
                           epoch2(1, 0, "G01") + obs2({40, 2.3e7});
  const ObsData d = read(text);
  ASSERT_EQ(d.epochs.size(), 2u);
  EXPECT_DOUBLE_EQ(pr(d, 0, GnssSystem::GPS, 1), 2.1e7);
  EXPECT_DOUBLE_EQ(pr(d, 1, GnssSystem::GPS, 1), 2.3e7);  // C1 is the second column now
  EXPECT_DOUBLE_EQ(d.epochs[1].obs[0].cn0_dbhz, 40.0);
  EXPECT_DOUBLE_EQ(d.epochs[1].obs[0].doppler_hz, 0.0);  // no D1 any more
}

TEST(RinexEvents, Flag3NewSiteFlags2And5Events) {
  const std::string text = header2() + epoch2(0, 0, "G01") + obs2({2.1e7, -100, 45}) +
                           event2(2, 1) + hl("                    ANTENNA MOVED", "COMMENT") +
                           epoch2(1, 5, "", 0) +  // external event at 12:00:01, no record
                           event2(3, 2) + hl("SITE2", "MARKER NAME") +
                           hl(" -3959400.0000  3385704.0000  3667523.0000", "APPROX POSITION XYZ") +
                           epoch2(2, 0, "G01") + obs2({2.1e7 + 2, -100, 45});
  const ObsData d = read(text);
  ASSERT_EQ(d.epochs.size(), 2u);  // events are not observation epochs
  EXPECT_EQ(d.header.marker_name, "SITE2");
  EXPECT_DOUBLE_EQ(d.header.approx_pos_ecef_m.x(), -3959400.0);
  EXPECT_DOUBLE_EQ(pr(d, 1, GnssSystem::GPS, 1), 2.1e7 + 2);
}

TEST(RinexEvents, Flag6CycleSlipRecordsAreSkipped) {
  const std::string text = header2() + epoch2(0, 0, "G01G02") + obs2({2.1e7, -100, 45}) + obs2({2.2e7, 200, 44}) +
                           epoch2(0, 6, "G02") + obs2({1, NAN, NAN}) +  // slip record of G02
                           epoch2(1, 0, "G01G02") + obs2({2.1e7 + 1, -100, 45}) + obs2({2.2e7 + 1, 200, 44});
  const ObsData d = read(text);
  ASSERT_EQ(d.epochs.size(), 2u);
  EXPECT_EQ(d.epochs[1].obs.size(), 2u);
  EXPECT_DOUBLE_EQ(pr(d, 1, GnssSystem::GPS, 2), 2.2e7 + 1);
}

TEST(RinexEvents, GlonassReadSbasSkippedBlankFieldsAndHeaderOrder) {
  // Header with the observation types before TIME OF FIRST OBS and MARKER NAME last.
  const std::string text =
      hl("     2.11           OBSERVATION DATA    M (MIXED)", "RINEX VERSION / TYPE") + kTypes2 +
      hl("     1.000", "INTERVAL") + hl("  2021     3    19    12     0    0.0000000     GPS", "TIME OF FIRST OBS") +
      hl("GSI3034", "MARKER NAME") + hl("", "END OF HEADER") +
      epoch2(0, 0, "G01R05S20G03") + obs2({2.1e7, NAN, 45}) + obs2({1.9e7, 300, 41}) + obs2({3.8e7, 0, 40}) +
      obs2({NAN, 100, 30});  // G03: no pseudorange
  const ObsData d = read(text);
  ASSERT_EQ(d.epochs.size(), 1u);
  ASSERT_EQ(d.epochs[0].obs.size(), 2u);  // G01 and R05; SBAS skipped, G03 without C1
  EXPECT_DOUBLE_EQ(d.epochs[0].obs[0].doppler_hz, 0.0);  // blank D1
  EXPECT_EQ(d.epochs[0].obs[1].sys, GnssSystem::GLONASS);
  EXPECT_DOUBLE_EQ(d.epochs[0].obs[1].pseudorange_m, 1.9e7);
  EXPECT_DOUBLE_EQ(d.header.interval_s, 1.0);
}

TEST(RinexEvents, Rinex3EventsAndCycleSlips) {
  const std::string hdr = hl("     3.04           OBSERVATION DATA    M", "RINEX VERSION / TYPE") +
                          hl("G    3 C1C D1C S1C", "SYS / # / OBS TYPES") +
                          hl("  2021     3    19    12     0    0.0000000     GPS", "TIME OF FIRST OBS") +
                          hl("", "END OF HEADER");
  const std::string text = hdr + epoch3(0, 0, 1) + obs3("G01", {21000000.0, -100, 45}) + event3(4, 2) +
                           hl("                    NEW TYPES BELOW", "COMMENT") + hl("G    2 S1C C1C", "SYS / # / OBS TYPES") +
                           epoch3(1, 6, 1) + obs3("G01", {1}) +  // a cycle-slip record
                           epoch3(1, 0, 1) + obs3("G01", {40, 21000001.0});
  const ObsData d = read(text, "case.rnx");
  ASSERT_EQ(d.epochs.size(), 2u);
  EXPECT_DOUBLE_EQ(pr(d, 1, GnssSystem::GPS, 1), 21000001.0);
}

/// Expect a RinexError naming `name:line`.
void expectError(const std::string& text, int line, const std::string& what) {
  try {
    read(text, "bad.21o");
    ADD_FAILURE() << "no error for: " << what;
  } catch (const RinexError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.21o:" + std::to_string(line) + ":"), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  }
}

TEST(RinexEvents, MalformedStillFailsWithFileAndLine) {
  const std::string h = header2();  // 5 lines
  expectError(h + epoch2(0, 7, "G01") + obs2({2.1e7, 0, 45}), 6, "epoch flag 7: expected 0-6");
  // The record count says 3 but the file ends after one record (line 8 is past the end).
  expectError(h + event2(4, 3) + hl("                    ONLY ONE", "COMMENT"), 8, "unexpected end of file");
  // A count that ends inside a two-line observation-type list.
  expectError(h + event2(4, 1) + hl("    10    C1    D1    S1    L1    P1    C2    P2    L2    D2", "# / TYPES OF OBSERV") +
                  hl("          S2", "# / TYPES OF OBSERV"),
              7, "ends inside");
  // A flag-0 epoch with a blank date is not an event: malformed.
  expectError(h + std::string(28, ' ') + "0  1G01\n" + obs2({2.1e7, 0, 45}), 6, "malformed epoch line");
  EXPECT_FALSE(::testing::Test::HasFailure());
}

}  // namespace
}  // namespace gf::gnss
