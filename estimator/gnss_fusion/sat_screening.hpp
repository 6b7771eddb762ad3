// Per-epoch satellite models and screening for the GNSS fusion: every observation of an epoch
// is modelled at a receiver position (satellite at transmission, Earth rotation, satellite
// clock, Klobuchar, Saastamoinen, weights from elevation and the reported std) and screened
// (elevation mask, reported std, track count, C/N0; each with a switch), then optionally tested
// against the current estimate (RAIM-like residual test for NLOS / multipath).
#pragma once

#include <map>
#include <vector>

#include <Eigen/Core>

#include "estimator/gnss/ephemeris.hpp"
#include "estimator/gnss_fusion/gnss_fusion_options.hpp"
#include "estimator/types/measurements.hpp"

namespace gf::gnss_fusion {

enum class Reject { None, NoEphemeris, Elevation, Std, Track, Cn0, Residual };
const char* rejectName(Reject r);
/// RINEX letter of a constellation ("G", "E", "C", "R", "J").
const char* systemLetter(GnssSystem s);

/// Clock group of a constellation (QZSS shares GPS's receiver clock), as an index 0..3.
int clockGroup(GnssSystem s);
constexpr int kClockGroups = 4;  // GPS(+QZSS), Galileo, BeiDou, GLONASS

struct SatMeas {
  GnssSystem sys = GnssSystem::GPS;
  int prn = 0;
  double pr_m = 0;                 // measured pseudorange, m
  bool has_doppler = false;
  double rr_mps = 0;               // observed range rate = -wavelength * doppler, m/s
  Eigen::Vector3d sat_pos = Eigen::Vector3d::Zero();  // ECEF of reception, m
  Eigen::Vector3d sat_vel = Eigen::Vector3d::Zero();  // ECEF of reception, m/s
  Eigen::Vector3d los = Eigen::Vector3d::Zero();      // unit, receiver -> satellite
  double corr_m = 0;               // -c*dts + iono + tropo, m
  double sat_drift_mps = 0;        // c * satellite clock drift, m/s
  double el_rad = 0, az_rad = 0;
  double sigma_pr_m = 1, sigma_rr_mps = 0.1;
  double residual_m = 0;           // pr - model at the test position/clock (residual test), m
  Reject reject = Reject::None;
  bool usable() const { return reject == Reject::None; }
};

struct PreparedEpoch {
  TimeNs t_ns = 0;
  double gps_time_s = 0;
  std::vector<SatMeas> sats;
  int usable() const;
  int acquiring() const;  // usable, or rejected only for too few tracked epochs (yet)
};

/// Models and screens every observation at receiver position rx_ecef (m).
PreparedEpoch prepareEpoch(const GnssEpoch& e, const gnss::NavData& nav, const Eigen::Vector3d& rx_ecef,
                           const GnssFusionOptions& o);

/// Element n/2 of v in ascending order (the upper median); v must not be empty.
double medianOf(std::vector<double> v);

/// Range of a satellite from rx plus the receiver-independent terms (no receiver clock), m.
double modelRange(const SatMeas& s, const Eigen::Vector3d& rx_ecef);

/// RAIM-like residual test of the usable satellites at rx_ecef: per clock group the receiver
/// clock is the median residual (>= 3 satellites) or `clock_pred` (when given); satellites with
/// |residual - clock| > max(residual_max_m, residual_sigmas * sigma) are rejected (Residual).
/// Returns how many were rejected.
int residualTest(PreparedEpoch& p, const Eigen::Vector3d& rx_ecef,
                 const std::map<int, double>* clock_pred, const GnssFusionOptions& o);

/// Innovation test against a predicted receiver state (window mode, after the initialization):
/// per clock group with a prediction in `clock_pred`, satellites with
/// |residual - clock| > gate_sigmas * sqrt(sigma_pr^2 + pred_sigma_m^2) are rejected (Residual).
/// pred_sigma_m: 1-sigma of the predicted range (antenna position and clock), m. When the test
/// would reject more than half of a group of >= 4 satellites, the prediction is taken to be
/// off (a clock jump) and that group is tested about its median residual instead.
/// Returns how many were rejected.
int innovationTest(PreparedEpoch& p, const Eigen::Vector3d& rx_ecef, const std::map<int, double>& clock_pred,
                   double gate_sigmas, double pred_sigma_m);

}  // namespace gf::gnss_fusion
