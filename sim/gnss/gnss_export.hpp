// GNSS files of a dataset (docs/dataset-format.md), from the receiver's truth log:
//   truth.csv       gps_week,tow_s,x_ecef_m,y_ecef_m,z_ecef_m,vx_ecef_mps,vy_ecef_mps,vz_ecef_mps,clock_bias_m,clock_drift_mps
//                   (antenna phase centre at the epoch's true reception time; gps_week/tow_s =
//                   the receiver's time tag, as in obs.rnx)
//   satellites.csv  t_ns,gps_week,tow_s,sat,elevation_deg,azimuth_deg,path,tracked,extra_delay_m,multipath_m
//                   (every satellite above the mask; path LOS | NLOS | blocked)
//   nav.rnx         RINEX 3.04 navigation: the ephemeris records the receiver used
//   obs.rnx         RINEX 3.04 observations of the (fault-injected) epochs, C1C D1C S1C
//                   (BeiDou C2I D2I S2I)
#pragma once

#include <string>
#include <vector>

#include "sim/gnss/gnss_truth.hpp"

namespace gf::sim {

constexpr const char* kGnssTruthHeader =
    "gps_week,tow_s,x_ecef_m,y_ecef_m,z_ecef_m,vx_ecef_mps,vy_ecef_mps,vz_ecef_mps,clock_bias_m,"
    "clock_drift_mps";
constexpr const char* kGnssSatellitesHeader =
    "t_ns,gps_week,tow_s,sat,elevation_deg,azimuth_deg,path,tracked,extra_delay_m,multipath_m";

/// All files are written atomically; throw std::runtime_error on I/O errors.
void writeGnssTruthCsv(const std::string& path, const GnssTruthLog& log);
void writeGnssSatellitesCsv(const std::string& path, const GnssTruthLog& log);
void writeGnssNav(const std::string& path, const GnssTruthLog& log);
/// approx_ecef_m: header APPROX POSITION XYZ (the world origin), m.
void writeGnssObs(const std::string& path, const std::vector<GnssEpoch>& epochs,
                  const Eigen::Vector3d& approx_ecef_m, double rate_hz);

/// "G05", "E11", "C23".
std::string satId(GnssSystem sys, int prn);

}  // namespace gf::sim
