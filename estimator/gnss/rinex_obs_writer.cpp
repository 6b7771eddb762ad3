// RINEX 3.04 observation writer (part of rinex_obs.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "estimator/gnss/ephemeris.hpp"
#include "estimator/gnss/gnss_time.hpp"
#include "estimator/gnss/rinex_obs.hpp"
#include "estimator/io/atomic_file.hpp"

namespace gf::gnss {
namespace {

std::string headerLine(const std::string& content, const std::string& label) {
  std::string s = content.substr(0, std::min<std::size_t>(60, content.size()));
  s.resize(60, ' ');
  return s + label + "\n";
}

std::string band(GnssSystem s) { return s == GnssSystem::BeiDou ? "2I" : "1C"; }

std::string fmtVal(double v, bool blank_if_zero) {
  if (blank_if_zero && v == 0.0) return std::string(16, ' ');
  char buf[40];
  std::snprintf(buf, sizeof buf, "%14.3f  ", v);
  return buf;
}

void writeHeader(std::ostream& out, const std::vector<GnssEpoch>& epochs, const ObsWriteOptions& opt) {
  const double t0 = epochs.empty() ? 0.0 : epochs.front().gps_time_s;
  const CalendarTime c = gpsSecondsToCalendar(t0);
  std::set<GnssSystem> systems;
  for (const auto& e : epochs)
    for (const auto& o : e.obs) systems.insert(o.sys);
  char buf[128];
  std::snprintf(buf, sizeof buf, "%9.2f%11s%-20s%-20s", 3.04, "", "OBSERVATION DATA", "M: Mixed");
  out << headerLine(buf, "RINEX VERSION / TYPE");
  std::snprintf(buf, sizeof buf, "%-20s%-20s%04d%02d%02d %02d%02d%02d GPS ", "groundfusion", "",
                c.year, c.month, c.day, c.hour, c.minute, static_cast<int>(c.second));
  out << headerLine(buf, "PGM / RUN BY / DATE");
  out << headerLine(opt.marker_name, "MARKER NAME");
  out << headerLine("NON_GEODETIC", "MARKER TYPE");
  out << headerLine("groundfusion        groundfusion", "OBSERVER / AGENCY");
  std::snprintf(buf, sizeof buf, "%-20s%-20s%-20s", "0", opt.receiver_type.substr(0, 20).c_str(), "0");
  out << headerLine(buf, "REC # / TYPE / VERS");
  out << headerLine("0                   SIMULATED", "ANT # / TYPE");
  const Eigen::Vector3d& p = opt.approx_pos_ecef_m;
  std::snprintf(buf, sizeof buf, "%14.4f%14.4f%14.4f", p.x(), p.y(), p.z());
  out << headerLine(buf, "APPROX POSITION XYZ");
  std::snprintf(buf, sizeof buf, "%14.4f%14.4f%14.4f", 0.0, 0.0, 0.0);
  out << headerLine(buf, "ANTENNA: DELTA H/E/N");
  for (GnssSystem s : systems) {
    const std::string b = band(s);
    std::snprintf(buf, sizeof buf, "%c  %3d C%s D%s S%s", systemLetter(s), 3, b.c_str(), b.c_str(), b.c_str());
    out << headerLine(buf, "SYS / # / OBS TYPES");
  }
  out << headerLine("DBHZ", "SIGNAL STRENGTH UNIT");
  std::snprintf(buf, sizeof buf, "%10.3f", opt.interval_s);
  out << headerLine(buf, "INTERVAL");
  std::snprintf(buf, sizeof buf, "%6d%6d%6d%6d%6d%13.7f     GPS", c.year, c.month, c.day, c.hour,
                c.minute, c.second);
  out << headerLine(buf, "TIME OF FIRST OBS");
  out << headerLine("  0", "GLONASS SLOT / FRQ #");
  out << headerLine(" C1C    0.000 C1P    0.000 C2C    0.000 C2P    0.000", "GLONASS COD/PHS/BIS");
  out << headerLine("", "END OF HEADER");
}

void writeEpoch(std::ostream& out, const GnssEpoch& e) {
  // Round to 0.1 us first so the calendar split never yields 60.0000000 s.
  const double t = std::round(e.gps_time_s * 1e7) / 1e7;
  const CalendarTime c = gpsSecondsToCalendar(t);
  char buf[96];
  std::snprintf(buf, sizeof buf, "> %4d %02d %02d %02d %02d%11.7f  0%3d", c.year, c.month, c.day,
                c.hour, c.minute, c.second, static_cast<int>(e.obs.size()));
  out << buf << "\n";
  for (const auto& o : e.obs) {
    std::snprintf(buf, sizeof buf, "%c%02d", systemLetter(o.sys), o.prn);
    out << buf << fmtVal(o.pseudorange_m, false) << fmtVal(o.doppler_hz, true) << fmtVal(o.cn0_dbhz, true);
    out << "\n";
  }
}

}  // namespace

void writeRinexObs(std::ostream& out, const std::vector<GnssEpoch>& epochs, const ObsWriteOptions& opt) {
  writeHeader(out, epochs, opt);
  for (const auto& e : epochs) writeEpoch(out, e);
}

void writeRinexObsFile(const std::string& path, const std::vector<GnssEpoch>& epochs,
                       const ObsWriteOptions& opt) {
  writeFileAtomically(path, [&](std::ostream& out) { writeRinexObs(out, epochs, opt); });
}

}  // namespace gf::gnss
