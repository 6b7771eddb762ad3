// What the physics of one run did (filled by PhysicsAuditor, sim/world/physics_audit.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace gf::sim {

/// Consecutive physics steps in which one robot geom touched one non-support geom.
struct UnplannedContact {
  std::string robot_geom, other_geom;
  double start_s = 0, end_s = 0;                   // scenario clock, s
  Eigen::Vector3d p_w = Eigen::Vector3d::Zero();   // first contact point, world, m
  Eigen::Vector2d robot_xy = Eigen::Vector2d::Zero();  // base position then, m
};

/// Commanded to drive, not moving (outside every fault window).
struct StuckSpan {
  double start_s = 0, end_s = 0;                   // s
  double cmd_mps = 0;                              // largest commanded |v| in the span, m/s
  Eigen::Vector2d robot_xy = Eigen::Vector2d::Zero();  // base position at the start, m
};

/// What one physical fault window did (wheel-truth samples, every 10 ms, inside the window).
struct FaultEffect {
  std::size_t fault_index = 0;  // index in SimConfig::faults
  std::string type;
  double start_s = 0, end_s = 0;
  int samples = 0;              // wheel-truth samples inside the window
  int symptom_samples = 0;      // of which a wheel slipped, skidded or spun in the air
  double body_speed_mean = 0;   // horizontal body speed, m/s
  double wheel_speed_mean = 0;  // mean |rim speed| of the two wheels, m/s
  Eigen::Vector2d robot_xy_start = Eigen::Vector2d::Zero();  // base position at the window start
  bool effective() const { return symptom_samples > 0; }
};

struct PhysicsAudit {
  std::vector<UnplannedContact> contacts;
  std::vector<StuckSpan> stuck;
  std::vector<FaultEffect> effects;  // one per physical fault (isPhysicalFault), in file order
};

}  // namespace gf::sim
