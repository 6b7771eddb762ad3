// Marginalization when the window slides: the oldest frame (with the landmarks anchored in it)
// or the second-newest frame is removed, and what the dropped factors said about the kept
// states becomes a linear prior (MarginalizationInfo, Schur complement).
#pragma once

#include <memory>
#include <vector>

#include "estimator/backend/problem_builder.hpp"

namespace gf {

/// Prior after removing window frame 0: the old prior, IMU/wheel/planar factors 0-1 and the
/// visual/depth factors of the landmarks (among `landmark_ids`) anchored in frame 0.
std::shared_ptr<MarginalizationInfo> marginalizeOldest(
    const FactorContext& c, Window& w, FeatureManager& fm, const std::vector<int>& landmark_ids,
    const std::shared_ptr<MarginalizationInfo>& prior);

/// Prior after removing the second-newest frame: only the old prior is marginalized (its
/// visual measurements are discarded, VINS-style). Returns `prior` unchanged when it does not
/// involve that frame.
std::shared_ptr<MarginalizationInfo> marginalizeSecondNewest(
    const FactorContext& c, Window& w, const std::shared_ptr<MarginalizationInfo>& prior);

/// Gauge hold (VINS-Mono double2vector): IMU, wheel, planar and visual factors and the
/// marginalization prior leave the world position and yaw of the window free, and the
/// linearized prior lets the solver drift along that null space (occlusion4: ~1 deg per frame
/// with IMU + wheel only, 19 deg in 1.5 s). Moves the whole window rigidly (rotation C about
/// world z, horizontal translation; velocities rotated) so that frame 0 gets back the x, y and
/// yaw it had before the solve (`T_w_i0_before`). Landmarks are anchored in frames: unchanged.
/// z is not held: holding it too made office3 quick sink/rise (ATE 0.028 -> 0.052 m, all in z).
/// With `prior` (may be null) its linearization point is moved the same way (movePrior), so
/// the prior does not pull the held window back (un-moved: office3 0.028 -> 0.046 m).
void holdGauge(Window& w, const Pose& T_w_i0_before, MarginalizationInfo* prior = nullptr);

/// A rigid move of world coordinates: x -> C (x - a) + b (C a rotation, a and b in m).
struct GaugeMove {
  Eigen::Quaterniond C = Eigen::Quaterniond::Identity();
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
};

/// Apply `g` to the kept linearization point of `prior` for the pose and speed-bias blocks of
/// the window's frames (p0 -> C (p0 - a) + b, q0 -> C q0, v0 -> C v0; biases unchanged) and
/// rotate their Jacobian columns into the moved tangent coordinates (position, velocity and,
/// Ceres' quaternion tangent being a LEFT perturbation, rotation columns times C^T). Then
/// r(moved states) = r(old states) exactly. Other kept blocks (extrinsic, GNSS) are untouched.
void movePrior(MarginalizationInfo& prior, const Window& w, const GaugeMove& g);

}  // namespace gf
