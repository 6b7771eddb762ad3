// GNSS faults on receiver epochs (applied to the sensor stream, epoch time on the scenario
// clock inside [start_s, end_s)):
//   gnss_blockage   no epoch at all (a receiver without fix outputs nothing)
//   gnss_few_sats   only the `count` (default 4) strongest satellites (C/N0, then PRN) remain
//   gnss_nlos       the `count` (default 3) weakest satellites arrive by reflection: pseudorange
//                   + `bias_m` (default 30 m, the extra path), C/N0 - `cn0_drop_db` (default 8)
#pragma once

#include <vector>

#include "estimator/types/measurements.hpp"
#include "sim/sim_config.hpp"

namespace gf::sim {

/// Applies every GNSS fault of `faults` active at the epoch's time. Returns false when the
/// epoch must be dropped.
bool applyGnssFaults(const std::vector<FaultSpec>& faults, GnssEpoch& epoch);

}  // namespace gf::sim
