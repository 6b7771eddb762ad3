// RINEX 3.04 navigation writer (part of rinex_nav.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "estimator/gnss/gnss_time.hpp"
#include "estimator/gnss/rinex_nav.hpp"
#include "estimator/io/atomic_file.hpp"

namespace gf::gnss {
namespace {

std::string headerLine(const std::string& content, const std::string& label) {
  std::string s = content.substr(0, std::min<std::size_t>(60, content.size()));
  s.resize(60, ' ');
  return s + label + "\n";
}

std::string d19(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%19.12E", v);
  return buf;
}

std::string epochText(char sys, int prn, double t_sys_s) {
  const CalendarTime c = gpsSecondsToCalendar(std::round(t_sys_s));
  char buf[40];
  std::snprintf(buf, sizeof buf, "%c%02d %04d %02d %02d %02d %02d %02d", sys, prn, c.year, c.month,
                c.day, c.hour, c.minute, static_cast<int>(std::lround(c.second)));
  return buf;
}

void writeOrbitLines(std::ostream& out, const std::vector<double>& v) {
  for (std::size_t i = 0; i < v.size(); i += 4) {
    out << "    ";
    for (std::size_t k = i; k < i + 4 && k < v.size(); ++k) out << d19(v[k]);
    out << "\n";
  }
}

void writeKepler(std::ostream& out, const KeplerEphemeris& e) {
  const bool bds = e.sys == GnssSystem::BeiDou;
  const bool dual_bgd = bds || e.sys == GnssSystem::Galileo;
  const double toc_sys = e.toc_s + (bds ? kBdtMinusGpsS : 0.0);
  out << epochText(systemLetter(e.sys), e.prn, toc_sys) << d19(e.af0) << d19(e.af1) << d19(e.af2) << "\n";
  writeOrbitLines(out, {static_cast<double>(e.iode), e.crs, e.delta_n, e.m0, e.cuc, e.e, e.cus,
                        e.sqrt_a, e.toe_sow, e.cic, e.omega0, e.cis, e.i0, e.crc, e.omega,
                        e.omega_dot, e.idot, e.codes, static_cast<double>(e.week), e.l2p_flag,
                        e.accuracy_m, static_cast<double>(e.health), e.tgd_s,
                        dual_bgd ? e.tgd2_s : static_cast<double>(e.iodc), e.tot_sow,
                        bds ? static_cast<double>(e.iodc) : e.fit_interval});
}

void writeGlonass(std::ostream& out, const GlonassEphemeris& g, int leap_s) {
  const double utc = g.toe_s - leap_s;
  out << epochText('R', g.prn, utc) << d19(g.tau_n_s) << d19(g.gamma_n) << d19(g.msg_frame_time_s) << "\n";
  const Eigen::Vector3d p = g.pos_m / 1e3, v = g.vel_mps / 1e3, a = g.acc_mps2 / 1e3;
  writeOrbitLines(out, {p.x(), v.x(), a.x(), static_cast<double>(g.health), p.y(), v.y(), a.y(),
                        static_cast<double>(g.freq_num), p.z(), v.z(), a.z(), g.age_days});
}

void writeHeader(std::ostream& out, const NavData& nav, int leap_s) {
  double t0 = 0.0;
  for (const auto& e : nav.kepler) t0 = t0 == 0.0 ? e.toc_s : std::min(t0, e.toc_s);
  const CalendarTime c = gpsSecondsToCalendar(t0);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%9.2f%11s%-20s%-20s", 3.04, "", "N: GNSS NAV DATA", "M: MIXED");
  out << headerLine(buf, "RINEX VERSION / TYPE");
  // Deterministic: the "file date" is the first record's date, not the wall clock.
  std::snprintf(buf, sizeof buf, "%-20s%-20s%04d%02d%02d %02d%02d%02d GPS ", "groundfusion", "",
                c.year, c.month, c.day, c.hour, c.minute, static_cast<int>(c.second));
  out << headerLine(buf, "PGM / RUN BY / DATE");
  if (nav.iono_gps.valid) {
    for (int k = 0; k < 2; ++k) {
      const auto& v = k == 0 ? nav.iono_gps.alpha : nav.iono_gps.beta;
      std::snprintf(buf, sizeof buf, "%-4s %12.4E%12.4E%12.4E%12.4E", k == 0 ? "GPSA" : "GPSB",
                    v[0], v[1], v[2], v[3]);
      out << headerLine(buf, "IONOSPHERIC CORR");
    }
  }
  std::snprintf(buf, sizeof buf, "%6d", leap_s);
  out << headerLine(buf, "LEAP SECONDS");
  out << headerLine("", "END OF HEADER");
}

}  // namespace

void writeRinexNav(std::ostream& out, const NavData& nav) {
  double t0 = nav.kepler.empty() ? 0.0 : nav.kepler.front().toc_s;
  if (t0 == 0.0 && !nav.glonass.empty()) t0 = nav.glonass.front().toe_s;
  const int leap_s = nav.leap_seconds >= 0 ? nav.leap_seconds : leapSecondsAtGps(t0);
  writeHeader(out, nav, leap_s);
  for (const auto& e : nav.kepler) writeKepler(out, e);
  for (const auto& g : nav.glonass) writeGlonass(out, g, leap_s);
}

void writeRinexNavFile(const std::string& path, const NavData& nav) {
  writeFileAtomically(path, [&](std::ostream& out) { writeRinexNav(out, nav); });
}

}  // namespace gf::gnss
