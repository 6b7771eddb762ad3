// Per-wheel contact truth of the differential-drive robot (assets/robot/robot.xml): rim speed
// (spin rate * true radius), the wheel centre's velocity along the body heading projected on
// the ground plane, and whether the wheel's collision geom is in contact. Rolling without slip
// means rim == ground while in contact; a spinning wheel on a slippery floor has rim > ground,
// a lifted wheel has no contact, a carpet-dragged robot has ground != 0 with rim ~ 0.
#pragma once

#include <mujoco/mujoco.h>

#include "sim/simulator.hpp"

namespace gf::sim {

class WheelContactProbe {
 public:
  /// Looks up the wheel bodies, joints and collision geoms (named "wheel_left",
  /// "wheel_right"); throws std::runtime_error when one is missing.
  WheelContactProbe(const mjModel* m, int base_body, double radius_m);

  /// Truth at the state in d (after mj_step1 / mj_forward).
  WheelTruthSample sample(const mjModel* m, const mjData* d, TimeNs t_ns) const;

 private:
  int base_ = -1;
  int body_[2] = {-1, -1}, geom_[2] = {-1, -1}, dof_[2] = {-1, -1};
  double radius_ = 0;  // m
};

}  // namespace gf::sim
