// Fault-injection hooks of one run (types, parameters and defaults: sim/faults/fault_params.hpp;
// the MJCF bodies the physics faults need: sim/faults/fault_models.hpp).
//
// Physics faults (applyPhysics, once per physics step before the step from t):
//   wheel_slip   the wheel geoms' sliding friction is `friction` inside the window, nominal
//                outside (the wheel geoms have contact priority, so theirs is the contact's);
//   suspension   a weld holds the chassis `lift_m` above its pose at the window start, wheels
//                free in the air and still driven by the route;
//   carpet_pull  the carpet under the robot is dragged at `speed` (ramped over `ramp_s`);
//   push         (alias collision) force_n along dir_deg on the chassis' centre of mass
//                (d->xfrc_applied of the base) inside the window, zero outside;
//   light_change the model's lights scaled (sim/faults/light_faults.hpp).
// Camera faults (queried by the simulator at each frame): occlusion (image + depth covered),
// darkness (exposure gain), motion_blur (sub-frame renders averaged over the exposure).
// People (peopleVisible): the world's walkers walk only inside people windows;
// dynamic_objects (peopleTime): they stand still outside its windows.
// Sensor faults (applySensors): imu/wheel/camera dropouts and wheel noise bursts
// (sim/faults/sensor_faults.hpp); GNSS blockage drops epochs, few_sats / nlos edit them.
// A fault is active in [start_s, end_s); the timeline reports exactly these windows.
#pragma once

#include <cstdint>
#include <vector>

#include <mujoco/mujoco.h>
#include <opencv2/core.hpp>

#include "sim/faults/light_faults.hpp"
#include "sim/faults/sensor_faults.hpp"
#include "sim/sim_config.hpp"
#include "sim/simulator.hpp"

namespace gf::sim {

class FaultInjector {
 public:
  /// Validates the fault list; throws std::runtime_error for unknown types, unknown
  /// parameters or bad windows. `seed` (the scenario seed) seeds the wheel noise bursts.
  explicit FaultInjector(const std::vector<FaultSpec>& faults, std::uint64_t seed = 1);

  bool empty() const { return faults_.empty(); }

  /// Looks up the wheel geoms and the fault bodies in the compiled model (built with
  /// faultModelXml) and keeps the nominal friction. Throws when a needed element is missing.
  void bind(const mjModel* m, int base_body);

  /// Physics hook at scenario time t_s, before the step from t_s.
  void applyPhysics(mjModel* m, mjData* d, double t_s);
  /// Sensor hook: may drop or alter measurements produced in this step (in time order).
  void applySensors(std::vector<Measurement>& batch);

  /// Camera exposure gain at t_s: `nominal` times every active darkness gain.
  double exposureGain(double t_s, double nominal) const;
  /// Motion-blur exposure (s) of a frame taken at t_s, 0 when none; subframes out.
  double blurExposure(double t_s, int& subframes) const;
  /// Whether the world's walkers are out at t_s (always, unless people faults are configured).
  bool peopleVisible(double t_s) const;
  /// The walkers' path time at t_s: t_s without dynamic_objects faults, else the time spent
  /// inside dynamic_objects windows up to t_s (they stand still outside them).
  double peopleTime(double t_s) const;
  /// Whether the camera frame at t_s is dropped (camera_dropout).
  bool cameraDropped(double t_s) const { return sensors_.cameraDropped(t_s); }
  /// Occlusion of the noise-free render at t_s (no-op when none is active).
  void applyImage(double t_s, cv::Mat& rgb_bgr8, cv::Mat& depth_m32f) const;

  /// What is injected, and when.
  const std::vector<FaultEvent>& timeline() const { return timeline_; }

 private:
  bool active(const FaultSpec& f, double t_s) const { return t_s >= f.start_s && t_s < f.end_s; }
  void applySlip(mjModel* m, double t_s);
  void applySuspension(mjModel* m, mjData* d, double t_s);
  void applyCarpet(mjData* d, double t_s);
  void applyPush(mjData* d, double t_s) const;

  std::vector<FaultSpec> faults_;
  std::vector<FaultEvent> timeline_;
  bool bound_ = false;
  int base_ = -1;                          // robot base body
  std::vector<int> wheel_geoms_;           // collision geoms of the wheels
  std::vector<double> nominal_friction_;   // their sliding friction
  int lift_mocap_ = -1, lift_weld_ = -1;   // suspension (mocap index, equality id)
  bool lifted_ = false;
  int carpet_act_ = -1;                    // carpet velocity actuator
  bool push_ = false;                      // push / collision faults configured
  SensorFaults sensors_;                   // dropouts, wheel noise bursts
  LightFaults lights_;                     // light_change
};

}  // namespace gf::sim
