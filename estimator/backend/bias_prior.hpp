// Accelerometer-bias prior from the IMU's specification, added once per initialization.
//
// Driving straight at constant speed, a pitch (roll) error and an accelerometer bias along x (y)
// explain the measurements equally well (g sin(theta) ~ b_a). Vision anchors the attitude in a
// textured scene; in a vision-poor one (wall2 640x480: 10-25 far features) nothing does, and the
// window's b_a and attitude drifted together along that direction: b_a reached (-1.0, -0.8)
// m/s^2 in 30 s (the sim's true bias is within 0.05 m/s^2 per axis), pitch -5 deg, z +1.5 m.
//
// The prior b_a ~ N(0, sigma^2 I) is the seed of the marginalization prior at initialization
// (a MarginalizationInfo with nothing dropped): it enters the solve once and passes to later
// frames through marginalization, so it does not grow with the run's length.
//
// Off by default (EstimatorOptions::acc_bias_prior_sigma = 0): with sigma 0.1, wall2 full went
// from 1.82 to 1.12 m ATE and most quick ATEs dropped, but the carpet-pull detection in the
// anomaly scenario came 0.13 s later, past its 0.5 s bound (numbers at the option).
#pragma once

#include <memory>

#include "estimator/backend/state.hpp"
#include "estimator/factors/marginalization.hpp"

namespace gf {

/// Residual (3) = b_a / sigma over a speed-bias block (9: v, b_a, b_g). sigma in m/s^2.
ceres::CostFunction* newAccBiasPriorCost(double sigma_mps2);

/// A ready marginalization prior holding only b_a ~ N(0, sigma^2) on frame f's speed-bias block.
std::shared_ptr<MarginalizationInfo> accBiasPrior(Frame& f, double sigma_mps2);

}  // namespace gf
