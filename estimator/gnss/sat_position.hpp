// Satellite position, velocity and clock from Keplerian broadcast ephemerides (IS-GPS-200
// 20.3.3.4.3, Galileo OS-SIS-ICD 5.1.1, BeiDou ICD 5.2.4.12 incl. the GEO rotation), ephemeris
// selection, transmit-time iteration and the Earth-rotation (Sagnac) correction.
#pragma once

#include <Eigen/Core>

#include "estimator/gnss/ephemeris.hpp"

namespace gf::gnss {

constexpr double kSpeedOfLight = 299792458.0;         // m/s
constexpr double kOmegaEarthWgs84 = 7.2921151467e-5;  // rad/s (IS-GPS-200, Galileo)
constexpr double kOmegaEarthBds = 7.2921150e-5;       // rad/s (BeiDou CGCS2000)
constexpr double kGmGps = 3.986005e14;                // m^3/s^2 (IS-GPS-200, also QZSS)
constexpr double kGmGalileo = 3.986004418e14;         // m^3/s^2 (Galileo, also BeiDou)

/// Satellite state at one instant, in the ECEF frame of that instant.
struct SatState {
  Eigen::Vector3d pos_ecef_m = Eigen::Vector3d::Zero();    // antenna phase centre (broadcast), m
  Eigen::Vector3d vel_ecef_mps = Eigen::Vector3d::Zero();  // m/s, in the rotating frame
  double clock_s = 0.0;          // satellite clock offset incl. relativistic term, no TGD, s
  double clock_drift_sps = 0.0;  // s/s
};

/// True for BeiDou geostationary satellites (C01-C05, C59-C63).
bool isBeidouGeo(GnssSystem sys, int prn);

/// Orbit + clock at GPS time t (s); velocity and drift by central differences (±0.5 s).
SatState keplerSatState(const KeplerEphemeris& eph, double t_gps_s);

/// Position only (rotating ECEF at t), m; `ecc_anomaly` receives E (rad) when non-null.
Eigen::Vector3d keplerPosition(const KeplerEphemeris& eph, double t_gps_s, double* ecc_anomaly = nullptr);

/// Clock offset (af0..af2 polynomial + relativistic F*e*sqrtA*sinE), no group delay, s.
double keplerClock(const KeplerEphemeris& eph, double t_gps_s);

/// Group delay to subtract from the clock for the single-frequency signal the SPP uses
/// (GPS/QZSS L1 C/A: TGD; Galileo E1: BGD E5b/E1 for I/NAV, BGD E5a/E1 for F/NAV; BeiDou B1I: TGD1), s.
double singleFrequencyGroupDelay(const KeplerEphemeris& eph);

/// The healthy record of (sys, prn) with toe nearest to t and |t - toe| <= max_age_s; for
/// Galileo I/NAV records are preferred over F/NAV. nullptr when none.
const KeplerEphemeris* selectEphemeris(const NavData& nav, GnssSystem sys, int prn, double t_gps_s,
                                       double max_age_s = 7200.0);

/// Satellite at signal transmission for a pseudorange received at t_rx (receiver time, GPS s).
struct TransmitSat {
  bool ok = false;
  double t_tx_gps_s = 0.0;  // transmission time, GPS s
  SatState state;           // at t_tx, ECEF of t_tx (apply earthRotation for the reception frame)
  double clock_l1_s = 0.0;  // clock_s - singleFrequencyGroupDelay, s
  double accuracy_m = 0.0;  // broadcast URA/SISA (as given), m
};
TransmitSat satelliteAtTransmit(const NavData& nav, GnssSystem sys, int prn, double t_rx_gps_s,
                                double pseudorange_m, double max_age_s = 7200.0);

/// Rotates a vector given in the ECEF frame of transmission into the ECEF frame of reception,
/// `tau_s` later (rotation about z by -omega*tau).
Eigen::Vector3d earthRotation(const Eigen::Vector3d& v_ecef, double tau_s);

}  // namespace gf::gnss
