// Parameter names, defaults and look-up of the injected fault types (FaultSpec::params).
//
//   wheel_slip   friction (unitless, default 0.05): sliding friction of the wheel geoms
//   suspension   lift_m (m, default 0.03): chassis held this far above its pose at the start
//   carpet_pull  speed (m/s, default 0.3), ramp_s (s, default 0.5), dir_deg (deg, world
//                direction of the pull, default: robot start yaw), x, y (m, carpet centre,
//                default: robot start position)
//   occlusion    fraction (0..1, default 1): share of image columns covered, from the left
//   darkness     gain (unitless, default 0.03): scene radiance factor at the sensor
//   motion_blur  exposure_s (s, default 0.03), subframes (default 8)
//   people       (no parameters): the world's walkers (sim/faults/people.hpp) walk only inside
//                the window(s); without a people fault they always walk
//   gnss_blockage, gnss_few_sats (count), gnss_nlos (count, bias_m, cn0_drop_db): see
//                sim/faults/gnss_faults.hpp
#pragma once

#include <string>
#include <vector>

#include "sim/sim_config.hpp"

namespace gf::sim {

/// The value of `name` in f.params, or `def` when absent.
double faultParam(const FaultSpec& f, const std::string& name, double def);

/// Names of the parameters a fault type accepts; throws std::runtime_error for an unknown type.
const std::vector<std::string>& faultParamNames(const std::string& type);

/// Throws std::runtime_error for an unknown type, an unknown parameter or a bad window.
void validateFault(const FaultSpec& f);

}  // namespace gf::sim
