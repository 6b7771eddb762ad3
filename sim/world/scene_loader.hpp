// Assembles one MuJoCo model from a world MJCF and a robot MJCF.
#pragma once

#include <string>
#include <vector>

#include "sim/world/mj_handles.hpp"

namespace gf::sim {

/// Compiles world + robot into one model. An in-memory wrapper MJCF (placed, virtually, in the
/// world file's directory so the world's relative asset paths keep working) includes the world
/// first, then the robot. The robot file must not reference asset files (meshes, textures):
/// those would resolve relative to the world's directory.
/// Throws std::runtime_error naming the file(s) and carrying MuJoCo's error text.
ModelPtr loadScene(const std::string& world_path, const std::string& robot_path);

/// As above, then includes each of `extra_mjcf` (complete <mujoco> documents, held in the VFS,
/// e.g. the fault bodies of sim/faults/fault_models.hpp) after the robot. With no extras the
/// compiled model is identical to the two-argument overload's.
ModelPtr loadScene(const std::string& world_path, const std::string& robot_path,
                   const std::vector<std::string>& extra_mjcf);

/// Checks the physics options the robot needs: timestep <= 2 ms, implicit integrator.
/// Throws std::runtime_error otherwise.
void checkPhysicsOptions(const mjModel* m);

}  // namespace gf::sim
