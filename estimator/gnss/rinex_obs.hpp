// RINEX observation files: reader for RINEX 3.0x and 2.10/2.11 producing gf::GnssEpoch (one
// single-frequency signal per satellite: pseudorange, Doppler, C/N0), and a RINEX 3.04 writer
// for the simulator's export (readable by RTKLIB).
//
// Signals chosen per system (first present in the file's obs types):
//   GPS C1C; QZSS C1C, C1X; Galileo C1C, C1X, C1B, C1Z; BeiDou (B1I) C2I, C2X, C1I; GLONASS C1C, C1P;
//   RINEX 2: C1, then P1. Doppler and C/N0 of the same band/attribute (D.., S..).
// Epoch time: GnssEpoch::gps_time_s = GPS seconds (gnss_time.hpp) and t_ns = gps_time_s in ns.
// GnssObservation::lock_count = consecutive epochs the satellite has had a pseudorange.
// Epoch flags: 0 and 1 are observation epochs; 2-5 (events; the epoch fields may be blank) are
// followed by special records: header records among them apply from there on (new observation
// types, a new site's marker and position), comments and the rest are skipped; 6 (cycle slips)
// is followed by records in the observation layout, read and dropped. SBAS and IRNSS records
// are read and skipped. Header records after the first line may come in any order.
#pragma once

#include <istream>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "estimator/gnss/rinex_common.hpp"
#include "estimator/types/measurements.hpp"

namespace gf::gnss {

struct ObsHeader {
  double version = 0.0;
  std::string marker_name;
  Eigen::Vector3d approx_pos_ecef_m = Eigen::Vector3d::Zero();  // header's approximate position, m
  double interval_s = 0.0;                                      // 0 when absent
  std::map<char, std::vector<std::string>> obs_types;  // system letter -> codes ("C1C"; RINEX 2: "C1")
  std::string time_system = "GPS";                     // of the epochs (GPS, GAL, BDT, GLO, QZS)
};

struct ObsData {
  ObsHeader header;
  std::vector<GnssEpoch> epochs;
};

/// Reads an observation file. Throws RinexError ("file:line: ...") on malformed input.
ObsData readRinexObs(const std::string& path);
ObsData readRinexObs(std::istream& in, const std::string& name);

/// What the writer puts in the header.
struct ObsWriteOptions {
  std::string marker_name = "GFSIM";
  std::string receiver_type = "groundfusion-sim";
  Eigen::Vector3d approx_pos_ecef_m = Eigen::Vector3d::Zero();  // m
  double interval_s = 1.0;                                      // s
};

/// Writes RINEX 3.04 observations (C1C/D1C/S1C; BeiDou C2I/D2I/S2I). A Doppler or C/N0 of
/// exactly 0 is written as blank (missing). Epochs are written in the order given.
void writeRinexObs(std::ostream& out, const std::vector<GnssEpoch>& epochs, const ObsWriteOptions& opt);
/// Same, to a file, written atomically.
void writeRinexObsFile(const std::string& path, const std::vector<GnssEpoch>& epochs,
                       const ObsWriteOptions& opt);

/// Carrier frequency of the single-frequency signal used for a system, Hz.
double signalFrequencyHz(GnssSystem sys);

}  // namespace gf::gnss
