// Marginalization helper: eliminates the inverse depths of the landmarks anchored in the
// oldest frame analytically (each is a 1-dim block: a scalar Schur complement per landmark)
// and hands the result to MarginalizationInfo as ONE linearized factor over the poses they
// touch. Same prior as adding every visual/depth factor to MarginalizationInfo (checked in
// tests/estimator/backend/landmark_schur_test.cpp), without the dense pseudo-inverse over
// ~150 landmark dimensions. Requires the constant extrinsic (analytic visual factor).
// Robust loss: Huber applied as IRLS weight (first-order part of Ceres' corrector).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <ceres/cost_function.h>

#include "estimator/backend/problem_builder.hpp"

namespace gf {

/// r = r0 and Jacobian S (tangent) at the linearization point, given in the ambient form
/// J_tangent * PlusJacobian^T (exact after multiplication by PlusJacobian). Pose blocks only.
class LinearizedPoseFactor : public ceres::CostFunction {
 public:
  LinearizedPoseFactor(Eigen::MatrixXd S, Eigen::VectorXd r0, int n_poses);
  bool Evaluate(double const* const* x, double* residuals, double** jac) const override;

 private:
  Eigen::MatrixXd S_;  // rows x 6 n_poses
  Eigen::VectorXd r0_;
};

struct LandmarkPrior {
  std::unique_ptr<ceres::CostFunction> cost;  // null when no landmark is anchored in frame 0
  std::vector<double*> blocks;                // pose blocks; blocks[0] = frame 0's pose
};

/// Linearized, landmark-free factor of all visual + depth factors of the landmarks in `ids`
/// anchored in window frame 0.
LandmarkPrior eliminateLandmarks(const FactorContext& c, Window& w, FeatureManager& fm,
                                 const std::vector<int>& ids);

}  // namespace gf
