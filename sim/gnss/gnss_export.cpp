#include "sim/gnss/gnss_export.hpp"

#include <cmath>
#include <cstdio>

#include "estimator/gnss/gnss_time.hpp"
#include "estimator/gnss/rinex_nav.hpp"
#include "estimator/gnss/rinex_obs.hpp"
#include "estimator/io/atomic_file.hpp"
#include "estimator/io/dataset_format.hpp"

namespace gf::sim {
namespace {

using dataset::formatDouble;

std::string weekTow(double gps_s) {
  const gnss::WeekTow wt = gnss::toWeekTow(gps_s);
  return std::to_string(wt.week) + ',' + formatDouble(wt.tow_s);
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

std::string satId(GnssSystem sys, int prn) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "%c%02d", gnss::systemLetter(sys), prn);
  return buf;
}

void writeGnssTruthCsv(const std::string& path, const GnssTruthLog& log) {
  writeFileAtomically(path, [&](std::ostream& o) {
    o << kGnssTruthHeader << '\n';
    for (const auto& e : log.epochs) {
      o << weekTow(e.gps_time_s);
      for (int k = 0; k < 3; ++k) o << ',' << formatDouble(e.pos_ecef_m[k]);
      for (int k = 0; k < 3; ++k) o << ',' << formatDouble(e.vel_ecef_mps[k]);
      o << ',' << formatDouble(e.clock_bias_m) << ',' << formatDouble(e.clock_drift_mps) << '\n';
    }
  });
}

void writeGnssSatellitesCsv(const std::string& path, const GnssTruthLog& log) {
  writeFileAtomically(path, [&](std::ostream& o) {
    o << kGnssSatellitesHeader << '\n';
    for (const auto& e : log.epochs)
      for (const auto& s : e.sats)
        o << e.t_ns << ',' << weekTow(e.gps_time_s) << ',' << satId(s.sys, s.prn) << ','
          << fixed(s.el_rad * 180 / M_PI, 3) << ',' << fixed(s.az_rad * 180 / M_PI, 3) << ','
          << signalPathName(s.path) << ',' << (s.tracked ? 1 : 0) << ','
          << fixed(s.extra_delay_m, 3) << ',' << fixed(s.multipath_m, 3) << '\n';
  });
}

void writeGnssNav(const std::string& path, const GnssTruthLog& log) {
  gnss::writeRinexNavFile(path, log.nav);
}

void writeGnssObs(const std::string& path, const std::vector<GnssEpoch>& epochs,
                  const Eigen::Vector3d& approx_ecef_m, double rate_hz) {
  gnss::ObsWriteOptions opt;
  opt.approx_pos_ecef_m = approx_ecef_m;
  opt.interval_s = rate_hz > 0 ? 1.0 / rate_hz : 1.0;
  gnss::writeRinexObsFile(path, epochs, opt);
}

}  // namespace gf::sim
