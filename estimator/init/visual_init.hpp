// Visual-inertial initialization with an RGB-D camera (metric, no scale to estimate):
//   1. relative camera poses between consecutive window frames by PnP RANSAC on the
//      depth-backprojected points of the previous frame (cv::solvePnPRansac),
//   2. gyro bias from those relative rotations vs the preintegrated ones (then repropagate),
//   3. velocities and gravity from the linear alignment of the preintegrated deltas,
//   4. gravity refined on the sphere of radius |g| (2-dof tangent corrections),
//   5. everything rotated into a gravity-aligned world (z up).
#pragma once

#include <string>
#include <vector>

#include "estimator/backend/feature_manager.hpp"
#include "estimator/backend/state.hpp"

namespace gf {

struct VisualInitOptions {
  int min_points = 15;          // PnP needs this many depth points per frame pair
  double ransac_px = 3.0;       // PnP reprojection threshold, px at focal 600
  double gravity = 9.81;        // m/s^2
  double max_gravity_err = 1.5; // |g| from the linear alignment must be this close, m/s^2
};

struct VisualInitResult {
  bool ok = false;
  std::string reason;                    // why it failed
  std::vector<Pose> T_w_i;               // per window frame, gravity aligned (yaw arbitrary)
  std::vector<Eigen::Vector3d> v_w;      // per window frame, m/s
  Eigen::Vector3d bg = Eigen::Vector3d::Zero();  // rad/s
  double gravity_norm_raw = 0;           // |g| before refinement, m/s^2
};

/// Runs the steps above on the whole window. Repropagates the window's preintegrations with
/// the estimated gyro bias (ba = 0) on success.
VisualInitResult visualInit(Window& w, const FeatureManager& fm, const Pose& T_i_c,
                            const VisualInitOptions& o);

}  // namespace gf
