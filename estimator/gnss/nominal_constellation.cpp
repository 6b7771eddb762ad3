#include "estimator/gnss/nominal_constellation.hpp"

#include <cmath>

#include "estimator/gnss/gnss_time.hpp"
#include "estimator/gnss/sat_position.hpp"

namespace gf::gnss {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kRecordStepS = 7200.0;

struct Shell {
  GnssSystem sys;
  double a_m, incl_deg;
  std::vector<int> slots_per_plane;
  int walker_f;  // phasing: slot offset between planes, in units of 360/total
};

std::vector<Shell> shells() {
  return {{GnssSystem::GPS, 26559.7e3, 55.0, {5, 5, 6, 5, 5, 5}, 1},
          {GnssSystem::Galileo, 29600.0e3, 56.0, {8, 8, 8}, 1},
          {GnssSystem::BeiDou, 27906.1e3, 55.0, {8, 8, 8}, 1}};
}

// Fills the raw week / seconds-of-week fields the RINEX writer needs.
void setTimes(KeplerEphemeris& e, double toe_gps_s) {
  e.toe_s = e.toc_s = toe_gps_s;
  const double sys_s = e.sys == GnssSystem::BeiDou ? toe_gps_s + kBdtMinusGpsS : toe_gps_s;
  const WeekTow wt = toWeekTow(sys_s);
  e.toe_sow = wt.tow_s;
  e.week = e.sys == GnssSystem::BeiDou ? wt.week - kBdtWeekOffset : wt.week;
  e.tot_sow = wt.tow_s;
  e.fit_interval = e.sys == GnssSystem::GPS ? 4.0 : 0.0;
  if (e.sys == GnssSystem::Galileo) e.codes = 517;  // I/NAV E1-B
}

KeplerEphemeris slotRecord(const Shell& s, int prn, double raan, double u0, double toe,
                           double t_ref) {
  KeplerEphemeris e;
  e.sys = s.sys;
  e.prn = prn;
  const double gm = s.sys == GnssSystem::GPS ? kGmGps : kGmGalileo;
  const double we = s.sys == GnssSystem::BeiDou ? kOmegaEarthBds : kOmegaEarthWgs84;
  const double n = std::sqrt(gm / (s.a_m * s.a_m * s.a_m));
  e.sqrt_a = std::sqrt(s.a_m);
  e.i0 = s.incl_deg * kDeg;
  setTimes(e, toe);
  // Inertial node fixed; the Earth's rotation angle is we * (t - t_ref) (arbitrary epoch).
  e.omega0 = std::remainder(raan - we * (toe - t_ref) + we * e.toe_sow, 2 * M_PI);
  e.m0 = std::remainder(u0 + n * (toe - t_ref), 2 * M_PI);
  e.accuracy_m = 2.0;
  e.iode = e.iodc = static_cast<int>(std::fmod(toe / kRecordStepS, 256.0));
  return e;
}

}  // namespace

NavData nominalConstellation(const NominalConstellationOptions& opt) {
  NavData nav;
  const double t0 = std::floor(opt.start_gps_s / kRecordStepS) * kRecordStepS;
  for (const Shell& s : shells()) {
    bool wanted = false;
    for (GnssSystem w : opt.systems) wanted = wanted || w == s.sys;
    if (!wanted) continue;
    int total = 0;
    for (int k : s.slots_per_plane) total += k;
    const int planes = static_cast<int>(s.slots_per_plane.size());
    int prn = s.sys == GnssSystem::BeiDou ? 19 : 1;  // C01-C05 are GEOs: MEO from C19
    for (int p = 0; p < planes; ++p) {
      const double raan = 2 * M_PI * p / planes + opt.phase_rad;
      for (int k = 0; k < s.slots_per_plane[p]; ++k, ++prn) {
        const double u0 = 2 * M_PI * k / s.slots_per_plane[p] +
                          2 * M_PI * s.walker_f * p / total + 0.5 * opt.phase_rad;
        for (double toe = t0; toe <= t0 + opt.span_s + 1e-6; toe += kRecordStepS)
          nav.kepler.push_back(slotRecord(s, prn, raan, u0, toe, t0));
      }
    }
  }
  // A mid-level broadcast ionosphere (typical GPS coefficients).
  nav.iono_gps.alpha = {1.1176e-8, 7.4506e-9, -5.9605e-8, -5.9605e-8};
  nav.iono_gps.beta = {9.0112e4, 0.0, -1.9661e5, -6.5536e4};
  nav.iono_gps.valid = true;
  nav.leap_seconds = 18;
  return nav;
}

}  // namespace gf::gnss
