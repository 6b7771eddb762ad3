// Bit-exact text form of a GnssEpoch stream (the dataset's gnss/epochs.csv, read back by the
// DatasetReader so that replayed runs see the identical estimator input; RINEX obs.rnx next to
// it is for other tools and rounds to mm).
//
// One row per observation; an epoch without observations is one row with sys "-":
//   t_ns,gps_time_s,sys,prn,pseudorange_m,doppler_hz,cn0_dbhz,pr_std_m,dopp_std_hz,lock_count,frequency_hz
// sys is the RINEX letter (G, E, C, R, J); numbers in shortest round-trip form.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "estimator/types/measurements.hpp"

namespace gf::gnss {

constexpr const char* kGnssEpochsHeader =
    "t_ns,gps_time_s,sys,prn,pseudorange_m,doppler_hz,cn0_dbhz,pr_std_m,dopp_std_hz,lock_count,"
    "frequency_hz";

/// Appends the rows of one epoch (no header).
void writeGnssEpochRows(std::ostream& out, const GnssEpoch& e);

/// Reads a whole file (header checked). Rows of one epoch must be consecutive; epoch times
/// strictly increase. Throws gf::InputError naming file:line.
std::vector<GnssEpoch> readGnssEpochsCsv(const std::string& path, const std::string& label);

}  // namespace gf::gnss
