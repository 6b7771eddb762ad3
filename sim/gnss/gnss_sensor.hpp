// The GNSS receiver on the simulated robot: antenna = the robot's "gnss" site, world placed on
// Earth by the world's geodetic origin (MJCF <custom><numeric name="geodetic_origin"
// data="lat_deg lon_deg height_m"/>, else the configured origin), ephemerides from the
// configured navigation file (or a nominal constellation), sky visibility by ray casting.
// Epochs at k / rate_hz on the scenario clock (first physics step at or after).
#pragma once

#include <cstdint>
#include <memory>

#include <mujoco/mujoco.h>

#include "sim/gnss/gnss_receiver.hpp"
#include "sim/gnss/sky_rays.hpp"

namespace gf::sim {

/// Reads the geodetic origin of a model into cfg (lat/lon/height); false when absent.
/// Throws when the field exists with the wrong size or out-of-range values.
bool readGeodeticOrigin(const mjModel* m, GnssSimConfig& cfg);

/// Navigation data for the configuration: the RINEX file, or a nominal constellation around
/// cfg.start_gps_s (span: duration_s + 4 h).
gnss::NavData loadConstellation(const GnssSimConfig& cfg, double duration_s);

class GnssSensor {
 public:
  GnssSensor(const mjModel* m, const GnssSimConfig& cfg, int robot_body, double duration_s,
             std::uint64_t seed);
  /// An epoch when one is due at t (after mj_step1 of that step), else false.
  bool sample(const mjModel* m, const mjData* d, TimeNs t, GnssEpoch& out);

  const GnssReceiver& receiver() const { return *receiver_; }
  const GnssSimConfig& config() const { return cfg_; }
  /// Ray-casting cost so far: total time (s) and number of rays.
  double rayTimeS() const { return ray_time_s_; }
  long rayCount() const { return ray_count_; }

 private:
  GnssSimConfig cfg_;
  int site_ = -1;
  std::unique_ptr<GnssReceiver> receiver_;
  std::unique_ptr<SkyRayCaster> rays_;
  std::int64_t next_epoch_ = 0;
  double ray_time_s_ = 0;
  long ray_count_ = 0;
};

}  // namespace gf::sim
