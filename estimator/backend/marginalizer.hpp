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

}  // namespace gf
