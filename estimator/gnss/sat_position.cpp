#include "estimator/gnss/sat_position.hpp"

#include <cmath>
#include <limits>

namespace gf::gnss {
namespace {

double gmOf(GnssSystem s) {
  return (s == GnssSystem::Galileo || s == GnssSystem::BeiDou) ? kGmGalileo : kGmGps;
}
double omegaEarthOf(GnssSystem s) { return s == GnssSystem::BeiDou ? kOmegaEarthBds : kOmegaEarthWgs84; }

// Eccentric anomaly from the mean anomaly (Newton iterations on Kepler's equation).
double solveKepler(double m, double e) {
  double ek = m;
  for (int i = 0; i < 30; ++i) {
    const double d = (ek - e * std::sin(ek) - m) / (1.0 - e * std::cos(ek));
    ek -= d;
    if (std::abs(d) < 1e-14) break;
  }
  return ek;
}

// Rotation matrices with the ICD's sign convention: R(phi) rotates the frame by phi.
Eigen::Matrix3d rotX(double a) {
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a);
  return r;
}
Eigen::Matrix3d rotZ(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1;
  return r;
}

}  // namespace

bool isBeidouGeo(GnssSystem sys, int prn) {
  return sys == GnssSystem::BeiDou && (prn <= 5 || prn >= 59);
}

Eigen::Vector3d keplerPosition(const KeplerEphemeris& eph, double t_gps_s, double* ecc_anomaly) {
  const double gm = gmOf(eph.sys), we = omegaEarthOf(eph.sys);
  const double a = eph.sqrt_a * eph.sqrt_a;
  const double tk = t_gps_s - eph.toe_s;
  const double n = std::sqrt(gm / (a * a * a)) + eph.delta_n;
  const double ek = solveKepler(eph.m0 + n * tk, eph.e);
  if (ecc_anomaly) *ecc_anomaly = ek;
  const double nu = std::atan2(std::sqrt(1.0 - eph.e * eph.e) * std::sin(ek), std::cos(ek) - eph.e);
  const double phi = nu + eph.omega;
  const double s2 = std::sin(2.0 * phi), c2 = std::cos(2.0 * phi);
  const double u = phi + eph.cus * s2 + eph.cuc * c2;
  const double r = a * (1.0 - eph.e * std::cos(ek)) + eph.crs * s2 + eph.crc * c2;
  const double inc = eph.i0 + eph.cis * s2 + eph.cic * c2 + eph.idot * tk;
  const double xp = r * std::cos(u), yp = r * std::sin(u);
  const bool geo = isBeidouGeo(eph.sys, eph.prn);
  // Right ascension of the ascending node; BeiDou GEO orbits are computed in an inertial-like
  // frame (no Earth rotation over tk) and rotated afterwards.
  const double big_omega = eph.omega0 + (eph.omega_dot - (geo ? 0.0 : we)) * tk - we * eph.toe_sow;
  const double co = std::cos(big_omega), so = std::sin(big_omega);
  const Eigen::Vector3d p(xp * co - yp * std::cos(inc) * so, xp * so + yp * std::cos(inc) * co,
                          yp * std::sin(inc));
  if (!geo) return p;
  constexpr double kGeoTilt = -5.0 * M_PI / 180.0;
  return rotZ(we * tk) * rotX(kGeoTilt) * p;
}

double keplerClock(const KeplerEphemeris& eph, double t_gps_s) {
  double ek = 0.0;
  keplerPosition(eph, t_gps_s, &ek);
  const double f = -2.0 * std::sqrt(gmOf(eph.sys)) / (kSpeedOfLight * kSpeedOfLight);  // s/m^0.5
  const double dt = t_gps_s - eph.toc_s;
  return eph.af0 + eph.af1 * dt + eph.af2 * dt * dt + f * eph.e * eph.sqrt_a * std::sin(ek);
}

SatState keplerSatState(const KeplerEphemeris& eph, double t_gps_s) {
  constexpr double h = 0.5;  // s, half step of the central differences
  SatState s;
  s.pos_ecef_m = keplerPosition(eph, t_gps_s);
  s.vel_ecef_mps = (keplerPosition(eph, t_gps_s + h) - keplerPosition(eph, t_gps_s - h)) / (2 * h);
  s.clock_s = keplerClock(eph, t_gps_s);
  s.clock_drift_sps = (keplerClock(eph, t_gps_s + h) - keplerClock(eph, t_gps_s - h)) / (2 * h);
  return s;
}

double singleFrequencyGroupDelay(const KeplerEphemeris& eph) {
  if (eph.sys == GnssSystem::Galileo) return eph.isGalileoFnav() ? eph.tgd_s : eph.tgd2_s;
  return eph.tgd_s;
}

const KeplerEphemeris* selectEphemeris(const NavData& nav, GnssSystem sys, int prn, double t_gps_s,
                                       double max_age_s) {
  const KeplerEphemeris* best = nullptr;
  double best_key = std::numeric_limits<double>::infinity();
  for (const auto& e : nav.kepler) {
    if (e.sys != sys || e.prn != prn || e.health != 0) continue;
    const double age = std::abs(t_gps_s - e.toe_s);
    if (age > max_age_s) continue;
    const double key = age + (e.isGalileoFnav() ? 1e6 : 0.0);  // I/NAV first
    if (key < best_key) best_key = key, best = &e;
  }
  return best;
}

TransmitSat satelliteAtTransmit(const NavData& nav, GnssSystem sys, int prn, double t_rx_gps_s,
                                double pseudorange_m, double max_age_s) {
  TransmitSat out;
  const double t_nominal = t_rx_gps_s - pseudorange_m / kSpeedOfLight;
  const KeplerEphemeris* eph = selectEphemeris(nav, sys, prn, t_nominal, max_age_s);
  if (!eph) return out;
  double t_tx = t_nominal;
  for (int i = 0; i < 3; ++i) t_tx = t_nominal - keplerClock(*eph, t_tx);
  out.t_tx_gps_s = t_tx;
  out.state = keplerSatState(*eph, t_tx);
  out.clock_l1_s = out.state.clock_s - singleFrequencyGroupDelay(*eph);
  out.accuracy_m = eph->accuracy_m;
  out.ok = true;
  return out;
}

Eigen::Vector3d earthRotation(const Eigen::Vector3d& v_ecef, double tau_s) {
  const double a = kOmegaEarthWgs84 * tau_s;
  const double c = std::cos(a), s = std::sin(a);
  return Eigen::Vector3d(c * v_ecef.x() + s * v_ecef.y(), -s * v_ecef.x() + c * v_ecef.y(), v_ecef.z());
}

}  // namespace gf::gnss
