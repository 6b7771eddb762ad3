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
//   dynamic_objects  (no parameters): the walkers are always in view but walk only inside the
//                window(s) and stand still (frozen where they stopped) outside
//   push         force_n (N, default 200), dir_deg (deg, world direction of the force, default
//                90 = +y); alias collision. The force acts on the chassis' centre of mass for
//                the whole window (impulse = force_n * (end - start))
//   light_change scale (unitless, default 0.05): every light and the headlight scaled by this
//                factor; period_s (s, default 0 = switched once for the window): > 0 flickers,
//                scale in the first half of each period, nominal in the second
//   imu_dropout, wheel_dropout, camera_dropout  (no parameters): no samples of that stream
//                inside the window
//   wheel_noise_burst  v_std (m/s, default 0.1), omega_std (rad/s, default 0.2): extra white
//                Gaussian noise on the reported speed and yaw rate (ticks unchanged)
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

/// What the fault implies, in words (written with the fault timeline); empty when unknown.
const std::string& faultTruth(const std::string& type);

/// Whether wheel odometry is wrong or missing while a fault of this type is active.
bool invalidatesWheelOdometry(const std::string& type);

/// Whether the fault acts through the physics on the robot (wheel_slip, suspension,
/// carpet_pull, push/collision): what it did is read off the physics, not off its window.
bool isPhysicalFault(const std::string& type);

}  // namespace gf::sim
