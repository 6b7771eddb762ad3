#include "estimator/gnss/spp_csv.hpp"

#include <cmath>

#include <fmt/format.h>

#include "estimator/gnss/gnss_time.hpp"

namespace gf::gnss {
namespace {

// Columns between tow_s and status, counted from the header so the two cannot disagree.
constexpr int numericColumns() {
  int commas = 0;
  for (const char* c = kSppCsvHeader; *c != '\0'; ++c) commas += *c == ',' ? 1 : 0;
  return commas + 1 - 3;  // less gps_week, tow_s and status
}

double clockOf(const SppResult& r, GnssSystem s) {
  const auto it = r.clock_bias_m.find(s);
  return it == r.clock_bias_m.end() ? NAN : it->second;
}

}  // namespace

std::string sppCsvRow(const SppResult& r) {
  const WeekTow wt = toWeekTow(r.gps_time_s);
  if (!r.valid) {
    std::string nans;
    for (int i = 0; i < numericColumns(); ++i) nans += ",nan";
    return fmt::format("{},{:.3f}{},{}", wt.week, wt.tow_s, nans, r.status);
  }
  const double nan_v = NAN;
  const Eigen::Vector3d v = r.vel_valid ? r.vel_ecef_mps : Eigen::Vector3d::Constant(nan_v);
  return fmt::format(
      "{},{:.3f},{:.4f},{:.4f},{:.4f},{:.9f},{:.9f},{:.4f},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},"
      "{:.3f},{:.3f},{:.4f},{:.4f},{:.4f},{:.4f},{},{},{}",
      wt.week, wt.tow_s, r.pos_ecef_m.x(), r.pos_ecef_m.y(), r.pos_ecef_m.z(), r.llh.lat_rad * 180 / M_PI,
      r.llh.lon_rad * 180 / M_PI, r.llh.height_m, r.n_sats, r.pdop, r.hdop, r.vdop, r.gdop,
      clockOf(r, GnssSystem::GPS), clockOf(r, GnssSystem::Galileo), clockOf(r, GnssSystem::BeiDou),
      v.x(), v.y(), v.z(), r.vel_valid ? r.clock_drift_mps : nan_v, r.n_excluded, r.raim_ok ? 1 : 0, r.status);
}

}  // namespace gf::gnss
