#include "estimator/gnss/rinex_nav.hpp"

#include <cmath>
#include <fstream>
#include <vector>

#include "estimator/gnss/gnss_time.hpp"

namespace gf::gnss {
namespace {

struct NavHeader {
  double version = 0.0;
  char file_type = ' ';
};

// One record: the system, PRN, epoch (calendar in the system's time scale), the 3 clock values
// of the first line and the broadcast-orbit values (4 per continuation line).
struct RawRecord {
  char sys = 'G';
  int prn = 0;
  CalendarTime epoch;
  double clock[3] = {0, 0, 0};
  std::vector<double> orbit;
};

void readIonoV3(const LineReader& r, const std::string& line, NavData& nav) {
  const std::string key = field(line, 0, 4);
  if (key != "GPSA" && key != "GPSB") return;
  auto& dst = key == "GPSA" ? nav.iono_gps.alpha : nav.iono_gps.beta;
  for (int i = 0; i < 4; ++i) dst[i] = parseDouble(r, line, 5 + 12 * i, 12);
  if (key == "GPSB") nav.iono_gps.valid = true;
}

NavHeader readHeader(LineReader& r, NavData& nav) {
  NavHeader h;
  std::string line = r.require("RINEX VERSION / TYPE");
  if (headerLabel(line) != "RINEX VERSION / TYPE") r.fail("first line must be RINEX VERSION / TYPE");
  h.version = parseDouble(r, line, 0, 9);
  h.file_type = field(line, 20, 1).empty() ? ' ' : line[20];
  if (h.version < 2.0 || h.version >= 4.0) r.fail("unsupported RINEX version " + field(line, 0, 9));
  if (h.version < 3.0 && h.file_type != 'N')
    r.fail("only GPS navigation files are supported for RINEX 2 (type N)");
  if (h.version >= 3.0 && h.file_type != 'N') r.fail("not a navigation file (type '" + field(line, 20, 1) + "')");
  while (true) {
    line = r.require("END OF HEADER");
    const std::string label = headerLabel(line);
    if (label == "END OF HEADER") break;
    if (label == "IONOSPHERIC CORR") readIonoV3(r, line, nav);
    if (label == "ION ALPHA" || label == "ION BETA") {
      auto& dst = label == "ION ALPHA" ? nav.iono_gps.alpha : nav.iono_gps.beta;
      for (int i = 0; i < 4; ++i) dst[i] = parseDouble(r, line, 2 + 12 * i, 12);
      if (label == "ION BETA") nav.iono_gps.valid = true;
    }
    if (label == "LEAP SECONDS") nav.leap_seconds = parseInt(r, line, 0, 6);
  }
  return h;
}

constexpr double kMaxOrbitValue = 1e9;  // bound on every broadcast-orbit field

int continuationLines(char sys, double version) {
  if (sys == 'R') return version >= 3.05 ? 4 : 3;
  if (sys == 'S') return 3;
  return 7;
}

// Parses one record whose first line is `line`. Returns false for a system we skip.
bool readRecord(LineReader& r, const std::string& line, const NavHeader& h, RawRecord& rec) {
  const bool v3 = h.version >= 3.0;
  const std::size_t data0 = v3 ? 23 : 22, cont0 = v3 ? 4 : 3;
  if (v3) {
    rec.sys = line[0];
    rec.prn = parseInt(r, line, 1, 2);
    rec.epoch = {parseInt(r, line, 4, 4), parseInt(r, line, 9, 2), parseInt(r, line, 12, 2),
                 parseInt(r, line, 15, 2), parseInt(r, line, 18, 2), parseDouble(r, line, 21, 2)};
  } else {
    rec.sys = 'G';
    rec.prn = parseInt(r, line, 0, 2);
    const int yy = parseInt(r, line, 3, 2);
    rec.epoch = {yy < 80 ? 2000 + yy : 1900 + yy, parseInt(r, line, 6, 2), parseInt(r, line, 9, 2),
                 parseInt(r, line, 12, 2), parseInt(r, line, 15, 2), parseDouble(r, line, 17, 5)};
  }
  if (std::string("GECRJSI").find(rec.sys) == std::string::npos)
    r.fail(std::string("unknown satellite system '") + rec.sys + "'");
  const CalendarTime& t = rec.epoch;
  if (rec.prn <= 0 || t.year < 1980 || t.year > 2200 || t.month < 1 || t.month > 12 ||
      t.day < 1 || t.day > 31 || t.hour < 0 || t.hour > 23 || t.minute < 0 || t.minute > 59 ||
      !(t.second >= 0 && t.second < 61))
    r.fail("malformed record epoch / PRN (expected PRN > 0, year 1980-2200, month 1-12, "
           "day 1-31, hh 0-23, mm 0-59, ss 0-60)");
  for (int i = 0; i < 3; ++i) rec.clock[i] = parseDouble(r, line, data0 + 19 * i, 19);
  const int n = continuationLines(rec.sys, h.version);
  for (int k = 0; k < n; ++k) {
    const std::string c = r.require("broadcast orbit line");
    if (!blankField(c, 0, cont0)) r.fail("expected a broadcast orbit continuation line");
    for (int i = 0; i < 4; ++i) {
      rec.orbit.push_back(parseDouble(r, c, cont0 + 19 * i, 19));
      // No broadcast value is near 1e9 (weeks, IODs, seconds of week, km); some become ints.
      if (std::abs(rec.orbit.back()) > kMaxOrbitValue)
        r.fail("broadcast orbit value " + field(c, cont0 + 19 * i, 19) +
               " out of range (expected |value| <= 1e9)");
    }
  }
  return rec.sys != 'S' && rec.sys != 'I';
}

// toe (seconds of week) as full time, taking the week that puts it nearest to toc.
double fullToe(double toc_sys_s, double toe_sow) {
  const double week_start = std::floor(toc_sys_s / kSecondsPerWeek) * kSecondsPerWeek;
  double t = week_start + toe_sow;
  if (t - toc_sys_s > kSecondsPerWeek / 2) t -= kSecondsPerWeek;
  if (t - toc_sys_s < -kSecondsPerWeek / 2) t += kSecondsPerWeek;
  return t;
}

KeplerEphemeris toKepler(const RawRecord& rec) {
  const std::vector<double>& o = rec.orbit;
  KeplerEphemeris e;
  e.sys = systemFromLetter(rec.sys);
  e.prn = rec.prn;
  const double shift = e.sys == GnssSystem::BeiDou ? -kBdtMinusGpsS : 0.0;  // BDT -> GPST
  const double toc_sys = calendarToGpsSeconds(rec.epoch);
  e.af0 = rec.clock[0], e.af1 = rec.clock[1], e.af2 = rec.clock[2];
  e.iode = static_cast<int>(o[0]), e.crs = o[1], e.delta_n = o[2], e.m0 = o[3];
  e.cuc = o[4], e.e = o[5], e.cus = o[6], e.sqrt_a = o[7];
  e.toe_sow = o[8], e.cic = o[9], e.omega0 = o[10], e.cis = o[11];
  e.i0 = o[12], e.crc = o[13], e.omega = o[14], e.omega_dot = o[15];
  e.idot = o[16], e.codes = o[17], e.week = static_cast<int>(o[18]), e.l2p_flag = o[19];
  e.accuracy_m = o[20], e.health = static_cast<int>(o[21]), e.tgd_s = o[22];
  if (e.sys == GnssSystem::Galileo || e.sys == GnssSystem::BeiDou) e.tgd2_s = o[23];
  else e.iodc = static_cast<int>(o[23]);
  e.tot_sow = o[24], e.fit_interval = o[25];
  if (e.sys == GnssSystem::BeiDou) e.iodc = static_cast<int>(o[25]);
  e.toc_s = toc_sys + shift;
  e.toe_s = fullToe(toc_sys, e.toe_sow) + shift;
  return e;
}

GlonassEphemeris toGlonass(const RawRecord& rec, int leap_s) {
  const std::vector<double>& o = rec.orbit;
  GlonassEphemeris g;
  g.prn = rec.prn;
  const double utc = calendarToGpsSeconds(rec.epoch);
  g.toe_s = utc + (leap_s >= 0 ? leap_s : leapSecondsAtUtc(rec.epoch));
  g.tau_n_s = rec.clock[0], g.gamma_n = rec.clock[1], g.msg_frame_time_s = rec.clock[2];
  g.pos_m = Eigen::Vector3d(o[0], o[4], o[8]) * 1e3;
  g.vel_mps = Eigen::Vector3d(o[1], o[5], o[9]) * 1e3;
  g.acc_mps2 = Eigen::Vector3d(o[2], o[6], o[10]) * 1e3;
  g.health = static_cast<int>(o[3]), g.freq_num = static_cast<int>(o[7]), g.age_days = o[11];
  return g;
}

}  // namespace

NavData readRinexNav(std::istream& in, const std::string& name) {
  rejectGzip(in, name);
  LineReader r(in, name);
  NavData nav;
  const NavHeader h = readHeader(r, nav);
  std::string line;
  while (r.next(line)) {
    if (line.find_first_not_of(' ') == std::string::npos) continue;
    RawRecord rec;
    if (!readRecord(r, line, h, rec)) continue;
    if (rec.sys == 'R') nav.glonass.push_back(toGlonass(rec, nav.leap_seconds));
    else nav.kepler.push_back(toKepler(rec));
  }
  return nav;
}

NavData readRinexNav(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RinexError(path + ": cannot open navigation file");
  return readRinexNav(in, path);
}

void mergeNav(NavData& a, const NavData& b) {
  a.kepler.insert(a.kepler.end(), b.kepler.begin(), b.kepler.end());
  a.glonass.insert(a.glonass.end(), b.glonass.begin(), b.glonass.end());
  if (!a.iono_gps.valid) a.iono_gps = b.iono_gps;
  if (a.leap_seconds < 0) a.leap_seconds = b.leap_seconds;
}

}  // namespace gf::gnss
