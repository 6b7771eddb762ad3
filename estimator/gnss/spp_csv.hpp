// CSV rows of single-point positioning results (groundfusion spp --out): one row per epoch,
// the columns of kSppCsvHeader; an unsolved epoch has its week and time of week, nan in every
// numeric column and the reason in `status`.
#pragma once

#include <string>

#include "estimator/gnss/spp.hpp"

namespace gf::gnss {

inline constexpr const char* kSppCsvHeader =
    "gps_week,tow_s,x_ecef_m,y_ecef_m,z_ecef_m,lat_deg,lon_deg,height_m,n_sats,pdop,hdop,vdop,"
    "gdop,clk_gps_m,clk_gal_m,clk_bds_m,vx_ecef_mps,vy_ecef_mps,vz_ecef_mps,clk_drift_mps,"
    "n_excluded,raim_ok,status";

/// One row (no newline) with the columns of kSppCsvHeader.
std::string sppCsvRow(const SppResult& r);

}  // namespace gf::gnss
