// What the physics of one run actually did, beside what the scenario declared: unplanned
// contacts of the robot, stretches where it was stuck, and the symptom each physical fault
// produced. The scenario layer turns this into "the run is invalid" (scenarios/run/validity.hpp):
// a carpet pulled where the robot is not, or a route into a desk, must not be graded as if the
// world had done what the file says.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "sim/sim_config.hpp"
#include "sim/simulator.hpp"
#include "sim/world/physics_audit_types.hpp"

namespace gf::sim {

struct AuditOptions {
  double step_height_m = 0.025;  // a wheel/caster contact at most this far above the sphere's
                                 // lowest point supports the robot (ground, slope, rug, the
                                 // road bumps' 2.2 cm, the carpet); higher, the wheel or the
                                 // caster (radius 3 cm) ran into something: unplanned
  double contact_gap_s = 0.1;    // contacts of one geom pair closer than this are one event, s
  double stuck_cmd_mps = 0.1;    // stuck: commanded |v| above this ...
  double stuck_speed_mps = 0.01; // ... while the body's horizontal speed is below this ...
  double stuck_min_s = 1.0;      // ... for longer than this, outside every fault window, s
  double slip_mps = 0.05;        // a wheel's symptom: |rim - ground| (or lateral, or rim speed
                                 // in the air) above this, m/s (the labels' slip threshold)
};

class PhysicsAuditor {
 public:
  /// Robot geoms: those of the subtree of base_body; support geoms: the wheels and caster.
  PhysicsAuditor(const mjModel* m, int base_body, const std::vector<FaultSpec>& faults,
                 const AuditOptions& opt = {});

  /// Every physics step, after mj_step1 (contacts and velocities at t_s); cmd_v_mps is the
  /// route's forward-speed command for the step.
  void step(const mjModel* m, const mjData* d, double t_s, double cmd_v_mps);
  /// Every wheel-truth sample (body speed and position at the same state).
  void wheel(const WheelTruthSample& w, double body_speed_mps, const Eigen::Vector2d& robot_xy);

  /// The audit so far, open spans closed at the last step.
  PhysicsAudit audit() const;

 private:
  struct Open {
    UnplannedContact c;
    int robot = -1, other = -1;  // geom ids
    double last_s = 0;           // last step in contact, s
  };
  bool insideFault(double t_s) const;
  void contacts(const mjModel* m, const mjData* d, double t_s, const Eigen::Vector2d& xy);
  void stuck(double t_s, double cmd_v_mps, double speed_mps, const Eigen::Vector2d& xy);

  AuditOptions opt_;
  int base_ = -1;
  std::vector<FaultSpec> faults_;
  std::vector<char> robot_geom_, support_geom_;  // per geom id
  std::vector<Open> open_;                        // contacts not yet closed
  std::vector<UnplannedContact> closed_;
  bool stuck_open_ = false;
  StuckSpan stuck_cur_;
  std::vector<StuckSpan> stuck_;
  std::vector<FaultEffect> effects_;
};

}  // namespace gf::sim
