// The calibration a user of the real robot would have: nominal intrinsics, mounting
// extrinsics from the model, IMU and wheel noise from the sensor configuration.
#pragma once

#include <mujoco/mujoco.h>

#include "estimator/types/calibration.hpp"
#include "sim/robot/diff_drive.hpp"
#include "sim/sim_config.hpp"

namespace gf::sim {

/// d: data after mj_forward (mounting poses read from the kinematics). cam: nominal intrinsics
/// (from the renderer). wheel_speed_quantum_mps: one tick per wheel period, m/s.
Calibration buildCalibration(const mjModel* m, const mjData* d, const DiffDriveRobot& robot,
                             const SimConfig& cfg, const CameraIntrinsics& cam,
                             double wheel_speed_quantum_mps);

/// Pinhole intrinsics from the camera's fovy (same formula as Renderer::intrinsics).
CameraIntrinsics intrinsicsFromFovy(const mjModel* m, int camera_id, int width, int height);

}  // namespace gf::sim
