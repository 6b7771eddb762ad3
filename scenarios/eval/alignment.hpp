// Trajectory alignment (Umeyama 1991 least squares): find the similarity that maps estimated
// positions onto ground-truth positions, p_gt ≈ s * R * p_est + t, as evo_ape does with
// `-a` (SE3, s = 1) and `-as` (SIM3). POSYAW is the 4-DoF version for gravity-aligned VIO: a
// rotation about world z only plus a translation (s = 1), solved in closed form.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "estimator/types/pose.hpp"

namespace gf::eval {

enum class AlignMode { SE3, SIM3, POSYAW, NONE };

/// "se3", "sim3", "posyaw", "none" (case-insensitive). Throws InputError otherwise.
AlignMode parseAlignMode(const std::string& name);
/// Inverse of parseAlignMode ("se3", ...).
std::string toString(AlignMode mode);

/// Similarity transform taking estimate-world coordinates to ground-truth-world coordinates.
struct Sim3 {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // R_gtw_estw
  Eigen::Vector3d t = Eigen::Vector3d::Zero();      // m, in the gt world
  double s = 1.0;                                   // scale (1 unless SIM3)

  Eigen::Vector3d apply(const Eigen::Vector3d& p_est) const { return s * (R * p_est) + t; }
  /// Aligned pose: rotation R * R_est, position s * R * p_est + t (evo: scale, then transform).
  Pose apply(const Pose& T_est) const;
};

/// Umeyama least-squares similarity gt ≈ s R est + t over matched point pairs (same size,
/// ≥ 3). with_scale = false gives the rigid (SE3) solution. Throws InputError when a scale is
/// asked for but the estimate has no spatial extent.
Sim3 umeyama(const std::vector<Eigen::Vector3d>& est, const std::vector<Eigen::Vector3d>& gt,
             bool with_scale);

/// 4-DoF least squares: yaw about z and a translation, no scale, closed form.
Sim3 alignPosYaw(const std::vector<Eigen::Vector3d>& est, const std::vector<Eigen::Vector3d>& gt);

/// Covariance of the positions about their centroid, m^2 (zero for none).
Eigen::Matrix3d positionCovariance(const std::vector<Eigen::Vector3d>& x);

/// Spread of the ground-truth positions along their second principal axis, m (0 for a point
/// or a straight line: then a position-only alignment leaves a rotation undetermined).
double secondaryExtent(const std::vector<Eigen::Vector3d>& gt);

/// Rotation fallback for degenerate geometry: R (SE3) or its yaw only (POSYAW) as the chordal
/// mean of R_gt_i R_est_iᵀ over the matched poses, t from the centroids, s = 1.
Sim3 alignFromOrientations(const std::vector<Pose>& est, const std::vector<Pose>& gt, bool yaw_only);

/// Dispatch on the mode (NONE gives the identity).
Sim3 align(const std::vector<Eigen::Vector3d>& est, const std::vector<Eigen::Vector3d>& gt,
           AlignMode mode);

}  // namespace gf::eval
