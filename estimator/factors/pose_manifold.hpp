// Pose parameter block and its manifold, shared by every factor and the back-end.
//   pose block: double[7] = [px py pz qx qy qz qw] = T_w_i (or T_i_c for the extrinsic),
//               position in metres, unit quaternion in Eigen memory order (x, y, z, w).
//   tangent:    6 = [dp (3, m), dtheta (3)] as defined by ceres::ProductManifold of
//               EuclideanManifold<3> and EigenQuaternionManifold (Ceres' quaternion tangent is a
//               LEFT perturbation, q+ = Exp(delta) * q, see ceres/manifold.h).
//   speed-bias block: double[9] = [v_w (3, m/s), ba (3, m/s^2), bg (3, rad/s)], Euclidean.
//   inverse-depth block: double[1] (1/m), Euclidean.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <ceres/manifold.h>
#include <ceres/product_manifold.h>

namespace gf {

constexpr int kPoseSize = 7;       // ambient size of a pose block
constexpr int kPoseTangent = 6;    // tangent size of a pose block
constexpr int kSpeedBiasSize = 9;  // [v_w, ba, bg]

/// The manifold of every pose block (IMU poses and the camera/wheel extrinsics).
using PoseManifold = ceres::ProductManifold<ceres::EuclideanManifold<3>, ceres::EigenQuaternionManifold>;

/// A new PoseManifold (caller or ceres::Problem takes ownership).
inline ceres::Manifold* newPoseManifold() { return new PoseManifold(); }

/// Templated view of a pose block: position and rotation (no copy, no normalisation).
template <typename T>
struct PoseView {
  Eigen::Map<const Eigen::Matrix<T, 3, 1>> p;  // position, m
  Eigen::Map<const Eigen::Quaternion<T>> q;    // rotation (x, y, z, w in memory)
  explicit PoseView(const T* block) : p(block), q(block + 3) {}
};

/// Write a pose (p, q) into a 7-block.
inline void poseToBlock(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, double* block) {
  const Eigen::Quaterniond qn = q.normalized();
  block[0] = p.x(); block[1] = p.y(); block[2] = p.z();
  block[3] = qn.x(); block[4] = qn.y(); block[5] = qn.z(); block[6] = qn.w();
}

/// 2 * vector part of q, with the sign of q chosen so that w >= 0: a small-angle rotation
/// error (rad) that is smooth and autodiff-friendly. Used as rotation residual everywhere.
template <typename T>
Eigen::Matrix<T, 3, 1> rotationError(const Eigen::Quaternion<T>& q) {
  const T s = q.w() < T(0) ? T(-2) : T(2);
  return s * q.vec();
}

}  // namespace gf
