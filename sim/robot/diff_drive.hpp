// Binds the differential-drive robot of assets/robot/robot.xml inside a compiled model:
// placement, wheel commands, and frame/velocity read-outs.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "estimator/types/pose.hpp"

namespace gf::sim {

/// Names the robot MJCF must define.
struct RobotNames {
  const char* base = "base";              // body with the free joint, frame b
  const char* wheel_left = "wheel_left";  // hinge joint, actuator and collision geom share it
  const char* wheel_right = "wheel_right";
  const char* imu_site = "imu";
  const char* gnss_site = "gnss";
  const char* camera = "rgbd";
};

class DiffDriveRobot {
 public:
  /// Looks up every named element; throws std::runtime_error naming a missing one.
  explicit DiffDriveRobot(const mjModel* m, const RobotNames& names = {});

  /// Puts the base at (x, y) with yaw, resting height from the model's reference pose, zero
  /// velocity. Call after mj_resetData; runs mj_forward.
  void place(const mjModel* m, mjData* d, double x, double y, double yaw_rad) const;
  /// Body velocity command -> wheel-speed targets (TRUE radius/track), clamped to the
  /// actuators' ctrlrange keeping the curvature.
  void command(const mjModel* m, mjData* d, double v_mps, double omega_radps) const;

  double wheelRadius() const { return radius_; }  // true, m
  double track() const { return track_; }         // true wheel separation, m
  double wheelAngleLeft(const mjData* d) const { return d->qpos[qadr_left_]; }    // rad
  double wheelAngleRight(const mjData* d) const { return d->qpos[qadr_right_]; }  // rad
  /// Mean rim speed of the two wheels, (|w_l| + |w_r|) / 2 * r, m/s.
  double wheelGroundSpeed(const mjData* d) const {
    return 0.5 * (std::abs(d->qvel[dadr_left_]) + std::abs(d->qvel[dadr_right_])) * radius_;
  }

  // Read-outs, valid after mj_step1 / mj_forward (kinematics and velocities current).
  Pose T_w_b(const mjData* d) const;
  Eigen::Vector3d v_w(const mjModel* m, const mjData* d) const;      // base origin, world, m/s
  Eigen::Vector3d omega_b(const mjModel* m, const mjData* d) const;  // body frame, rad/s
  Pose T_w_imu(const mjData* d) const;
  Eigen::Vector3d imuVelocityWorld(const mjModel* m, const mjData* d) const;  // m/s
  Eigen::Vector3d imuOmegaWorld(const mjModel* m, const mjData* d) const;     // rad/s

  // Mounting poses in the body frame (from the model's reference kinematics).
  Pose T_b_imu(const mjData* d) const;
  Pose T_b_gnss(const mjData* d) const;
  Pose T_b_cam_optical(const mjData* d) const;  // optical frame: x right, y down, z forward

  int cameraId() const { return cam_; }
  int baseBodyId() const { return base_; }

 private:
  int base_ = -1, free_qadr_ = -1, free_dadr_ = -1;
  int qadr_left_ = -1, qadr_right_ = -1, dadr_left_ = -1, dadr_right_ = -1;
  int act_left_ = -1, act_right_ = -1;
  int imu_ = -1, gnss_ = -1, cam_ = -1;
  double radius_ = 0, track_ = 0;
};

}  // namespace gf::sim
