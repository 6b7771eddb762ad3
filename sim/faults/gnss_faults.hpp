// GNSS faults on receiver epochs (applied to the sensor stream, epoch time on the scenario
// clock inside [start_s, end_s)):
//   gnss_blockage / gnss_outage   no epoch at all (a receiver without fix outputs nothing)
//   gnss_few_sats / gnss_few_satellites
//                   only the `count` (default 4) strongest satellites (C/N0, then PRN) remain
//   gnss_nlos       the `count` (default 3) weakest satellites arrive by reflection: pseudorange
//                   + `bias_m` (default 30 m, the extra path), C/N0 - `cn0_drop_db` (default 8)
//   gnss_multipath  extra delay `delay_m` (default 15 m) and C/N0 - `cn0_drop_db` (default 3)
//                   on satellite `prn` (of system `sys`: 0 GPS, 1 Galileo, 2 BeiDou; default
//                   any) or, without `prn`, on the `count` (default 2) weakest
//   gnss_noise      extra white noise: pseudorange std `sigma_m` (default 3 m), Doppler std
//                   `dopp_sigma_hz` (default 0); the noise is seeded by (epoch time, satellite)
//                   so faults stay stateless and deterministic
#pragma once

#include <vector>

#include "estimator/types/measurements.hpp"
#include "sim/sim_config.hpp"

namespace gf::sim {

/// Applies every GNSS fault of `faults` active at the epoch's time. Returns false when the
/// epoch must be dropped.
bool applyGnssFaults(const std::vector<FaultSpec>& faults, GnssEpoch& epoch);

}  // namespace gf::sim
