// A nominal constellation for any date: circular Walker-like orbits written as broadcast
// Keplerian ephemerides (so every consumer — receiver simulation, SPP, RINEX export — treats
// them like real navigation data). GPS: 6 planes A-F x 5-6 slots (31 satellites, 55 deg,
// a = 26559.7 km); Galileo: Walker 24/3/1 (56 deg, 29600 km); BeiDou MEO: Walker 24/3/1
// (55 deg, 27906 km). Not the real sky of that date: the planes' orientation is arbitrary.
#pragma once

#include <vector>

#include "estimator/gnss/ephemeris.hpp"

namespace gf::gnss {

struct NominalConstellationOptions {
  double start_gps_s = 0;      // first record's toe, GPS s (rounded down to 2 h)
  double span_s = 86400;       // records every 2 h until start + span
  double phase_rad = 0;        // rotates every plane's node and slot (a different sky)
  std::vector<GnssSystem> systems = {GnssSystem::GPS, GnssSystem::Galileo, GnssSystem::BeiDou};
};

/// Ephemerides (healthy, zero clock) every 2 h, plus a typical Klobuchar parameter set and
/// 18 leap seconds.
NavData nominalConstellation(const NominalConstellationOptions& opt);

}  // namespace gf::gnss
