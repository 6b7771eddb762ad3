// RINEX navigation files: reader for RINEX 3.0x (mixed or single system: GPS, Galileo, BeiDou,
// QZSS Keplerian records, GLONASS state vectors; SBAS/IRNSS records are skipped) and RINEX
// 2.10/2.11 GPS navigation, including header ionosphere coefficients (GPSA/GPSB, ION ALPHA/ION
// BETA) and leap seconds; and a RINEX 3.04 writer (the simulator's export, readable by RTKLIB).
// Compressed files are not read: gzip input is rejected with a clear message.
#pragma once

#include <ostream>
#include <string>

#include "estimator/gnss/ephemeris.hpp"
#include "estimator/gnss/rinex_common.hpp"

namespace gf::gnss {

/// Reads a navigation file. Throws RinexError ("file:line: ...") on malformed records or
/// unsupported versions/types, and when the file cannot be opened.
NavData readRinexNav(const std::string& path);
/// Same, from a stream; `name` is used in error messages.
NavData readRinexNav(std::istream& in, const std::string& name);

/// Appends b's records to a (the header values of a are kept unless a lacks them).
void mergeNav(NavData& a, const NavData& b);

/// Writes RINEX 3.04 mixed navigation data (Keplerian records and GLONASS records).
void writeRinexNav(std::ostream& out, const NavData& nav);
/// Same, to a file, written atomically (complete or absent). Throws on I/O errors.
void writeRinexNavFile(const std::string& path, const NavData& nav);

}  // namespace gf::gnss
