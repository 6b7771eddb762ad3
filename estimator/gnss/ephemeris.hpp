// Broadcast navigation data: Keplerian ephemerides (GPS, Galileo, BeiDou, QZSS), GLONASS
// state-vector ephemerides (stored, not propagated yet), Klobuchar parameters, leap seconds.
// Times are GPS seconds (see gnss_time.hpp); angles radians; lengths metres.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "estimator/types/measurements.hpp"

namespace gf::gnss {

/// One Keplerian broadcast ephemeris record (IS-GPS-200 / Galileo OS-SIS-ICD / BeiDou ICD).
struct KeplerEphemeris {
  GnssSystem sys = GnssSystem::GPS;
  int prn = 0;
  double toc_s = 0.0;  // clock reference time, GPS seconds
  double toe_s = 0.0;  // ephemeris reference time, GPS seconds
  double af0 = 0.0;    // clock bias, s
  double af1 = 0.0;    // clock drift, s/s
  double af2 = 0.0;    // clock drift rate, s/s^2
  double sqrt_a = 0.0;     // sqrt of semi-major axis, m^0.5
  double e = 0.0;          // eccentricity
  double i0 = 0.0;         // inclination at toe, rad
  double omega0 = 0.0;     // longitude of ascending node at weekly epoch, rad
  double omega = 0.0;      // argument of perigee, rad
  double m0 = 0.0;         // mean anomaly at toe, rad
  double delta_n = 0.0;    // mean motion difference, rad/s
  double idot = 0.0;       // inclination rate, rad/s
  double omega_dot = 0.0;  // rate of right ascension, rad/s
  double cuc = 0.0, cus = 0.0;  // argument of latitude harmonic corrections, rad
  double crc = 0.0, crs = 0.0;  // orbit radius harmonic corrections, m
  double cic = 0.0, cis = 0.0;  // inclination harmonic corrections, rad
  double tgd_s = 0.0;   // GPS/QZSS TGD; Galileo BGD E5a/E1; BeiDou TGD1 (B1I/B3I), s
  double tgd2_s = 0.0;  // Galileo BGD E5b/E1; BeiDou TGD2 (B2I/B3I), s
  int iode = 0;         // IODE (GPS/QZSS), IODnav (Galileo), AODE (BeiDou)
  int iodc = 0;         // IODC (GPS/QZSS), AODC (BeiDou)
  int health = 0;       // 0 = healthy
  double accuracy_m = 0.0;  // URA / SISA / URA index as given, m
  // Raw record fields, kept so that a record can be written back unchanged.
  double toe_sow = 0.0;      // toe as seconds of the system's week
  int week = 0;              // week number as written in the file (system's own numbering)
  double codes = 0.0;        // L2 codes (GPS/QZSS) or data sources (Galileo), as given
  double l2p_flag = 0.0;     // L2 P data flag (GPS/QZSS), as given
  double tot_sow = 0.0;      // transmission time of message, s of week
  double fit_interval = 0.0; // fit interval (GPS/QZSS, h) or AODC (BeiDou), as given

  /// Galileo F/NAV (data sources bit 1) rather than I/NAV.
  bool isGalileoFnav() const { return sys == GnssSystem::Galileo && (static_cast<int>(codes) & 2); }
};

/// GLONASS broadcast ephemeris (PZ-90 state vector at toe). Stored for the export path.
struct GlonassEphemeris {
  int prn = 0;
  double toe_s = 0.0;     // epoch, GPS seconds (converted from the record's UTC epoch)
  double tau_n_s = 0.0;   // -TauN as written in RINEX (clock bias), s
  double gamma_n = 0.0;   // relative frequency bias
  double msg_frame_time_s = 0.0;  // message frame time, s of UTC week
  Eigen::Vector3d pos_m = Eigen::Vector3d::Zero();    // PZ-90 position, m
  Eigen::Vector3d vel_mps = Eigen::Vector3d::Zero();  // velocity, m/s
  Eigen::Vector3d acc_mps2 = Eigen::Vector3d::Zero(); // lunisolar acceleration, m/s^2
  int health = 0;
  int freq_num = 0;       // frequency channel number k
  double age_days = 0.0;  // age of operation information, days
};

/// GPS Klobuchar ionosphere coefficients (IS-GPS-200 20.3.3.5.1.7).
struct KlobucharParams {
  std::array<double, 4> alpha{};  // s, s/semicircle, s/semicircle^2, s/semicircle^3
  std::array<double, 4> beta{};   // s, s/semicircle, s/semicircle^2, s/semicircle^3
  bool valid = false;
};

/// Everything read from one (or several merged) navigation files.
struct NavData {
  std::vector<KeplerEphemeris> kepler;
  std::vector<GlonassEphemeris> glonass;
  KlobucharParams iono_gps;
  int leap_seconds = -1;  // GPS - UTC from the header, -1 when absent
};

/// RINEX system letter <-> GnssSystem ('G','E','C','R','J'). Throws std::invalid_argument.
GnssSystem systemFromLetter(char c);
char systemLetter(GnssSystem s);

}  // namespace gf::gnss
