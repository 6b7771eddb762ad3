// Single-point positioning from one epoch of pseudoranges (and Dopplers) with broadcast
// ephemerides: weighted least squares (elevation-dependent variances), one receiver clock per
// constellation (QZSS shares GPS's), elevation mask, Klobuchar + Saastamoinen corrections,
// RAIM-style fault detection and exclusion (chi-square test, exclude the largest standardized
// residual, iterate), DOP, and velocity + clock drift from Doppler.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "estimator/gnss/ephemeris.hpp"
#include "estimator/gnss/geodesy.hpp"
#include "estimator/types/measurements.hpp"

namespace gf::gnss {

struct SppOptions {
  double elevation_mask_deg = 15.0;   // deg, satellites below are not used
  int max_iterations = 15;            // Gauss-Newton iterations per solve
  double convergence_m = 1e-4;        // m, stop when the update is smaller
  bool use_iono = true;               // Klobuchar (GPS coefficients, scaled per frequency)
  bool use_tropo = true;              // Saastamoinen + mapping
  double relative_humidity = 0.7;     // for the standard atmosphere, 0..1
  double code_sigma_m = 0.3;          // m, sigma^2 = s^2 + s^2/sin^2(el) (receiver noise part)
  double code_bias_sigma_m = 0.3;     // m, unmodelled code biases
  double iono_residual_fraction = 0.5;  // sigma of the Klobuchar error as a fraction of its delay
  double tropo_sigma_m = 0.3;         // m, sigma of the tropo model error at zenith (/(sin el + 0.1))
  double max_ephemeris_age_s = 7200;  // s, |t - toe| allowed
  double min_cn0_dbhz = 0.0;          // dB-Hz, observations below are ignored
  bool raim = true;                   // fault detection and exclusion
  double raim_false_alarm = 1e-3;     // chi-square test false-alarm probability
  int raim_max_exclusions = 3;
  double doppler_sigma_mps = 0.1;     // m/s at zenith (sigma^2 = s^2 + s^2/sin^2(el))
  std::vector<GnssSystem> systems = {GnssSystem::GPS, GnssSystem::Galileo, GnssSystem::BeiDou,
                                     GnssSystem::QZSS};  // GLONASS is not supported
};

/// Per-satellite outcome of one SPP epoch.
struct SppSatellite {
  GnssSystem sys = GnssSystem::GPS;
  int prn = 0;
  double az_rad = 0.0, el_rad = 0.0;
  double residual_m = 0.0;        // pseudorange minus model at the solution, m
  double sigma_m = 0.0;           // modelled pseudorange std, m
  double iono_m = 0.0, tropo_m = 0.0;  // applied corrections, m
  double doppler_residual_mps = 0.0;   // range-rate residual at the velocity solution, m/s
  bool used = false;              // in the final position solution
  bool excluded = false;          // removed by RAIM
};

struct SppResult {
  bool valid = false;
  std::string status;                 // "ok" or why not
  double gps_time_s = 0.0;            // epoch, GPS seconds
  Eigen::Vector3d pos_ecef_m = Eigen::Vector3d::Zero();
  Geodetic llh;
  std::map<GnssSystem, double> clock_bias_m;  // c * receiver clock bias per constellation, m
  bool vel_valid = false;
  Eigen::Vector3d vel_ecef_mps = Eigen::Vector3d::Zero();
  double clock_drift_mps = 0.0;       // c * receiver clock drift, m/s
  double gdop = 0.0, pdop = 0.0, hdop = 0.0, vdop = 0.0;
  int n_sats = 0;                     // satellites in the final solution
  int n_excluded = 0;                 // by RAIM
  double chi2 = 0.0;                  // weighted sum of squared residuals
  int dof = 0;                        // n_sats - unknowns
  bool raim_ok = true;                // chi-square test passed (or not testable)
  std::vector<SppSatellite> sats;     // every satellite with an ephemeris
};

/// Solves one epoch. `initial_ecef_m` (optional) seeds the iteration (else the Earth's centre).
/// Never throws for bad geometry: returns valid = false with a status.
SppResult solveSpp(const GnssEpoch& epoch, const NavData& nav, const SppOptions& opt = {},
                   const Eigen::Vector3d* initial_ecef_m = nullptr);

/// Upper (1 - p) quantile of the chi-square distribution with `dof` degrees of freedom
/// (Wilson-Hilferty approximation), for the RAIM test.
double chiSquareThreshold(int dof, double p);

}  // namespace gf::gnss
