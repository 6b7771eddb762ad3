// MJCF pieces the physics faults need in the compiled model, added by the scene loader after
// the world and the robot only when such a fault is configured (so runs without these faults
// compile exactly the same model).
//
//   suspension   mocap body "gf_lift" and an inactive weld "gf_lift" (gf_lift <-> base,
//                identity relative pose); the injector moves the mocap body to the base pose
//                + lift at the fault start and switches m->eq_active on inside the window.
//   carpet_pull  body "gf_carpet": a 2 m x 2 m, 2 mm thick carpet whose underside floats 1 mm
//                above the floor (no floor contact: excluded), on slide joint
//                "gf_carpet_slide" along the pull direction, driven by velocity actuator
//                "gf_carpet_drive" (kv 300 N s/m, 400 N limit). Centred on the robot start.
#pragma once

#include <string>
#include <vector>

#include "sim/sim_config.hpp"

namespace gf::sim {

/// Names shared by the MJCF pieces and the injector.
struct FaultModelNames {
  static constexpr const char* lift_body = "gf_lift";
  static constexpr const char* lift_weld = "gf_lift";
  static constexpr const char* carpet_body = "gf_carpet";
  static constexpr const char* carpet_joint = "gf_carpet_slide";
  static constexpr const char* carpet_actuator = "gf_carpet_drive";
};

/// Complete <mujoco> documents to include after the robot (empty when no fault needs one).
std::vector<std::string> faultModelXml(const SimConfig& cfg);

}  // namespace gf::sim
