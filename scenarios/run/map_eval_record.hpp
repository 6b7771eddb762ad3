// record --map: the dataset's reference map. After a dataset is written, its RGB-D frames are
// fused at the ground-truth camera poses (no estimator in record: a keyframe whenever the camera
// moved 10 cm or 5 deg, or 0.5 s passed, since the last one) into map_gt_poses.ply and
// occupancy.pgm in the dataset folder, graded against the scenario's true geometry (the
// dataset was just rendered from it) into map.json.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "scenarios/core/scenario.hpp"

namespace gf {

struct DatasetMapOptions {
  double keyframe_m = 0.10;    // camera translation between keyframes, m
  double keyframe_rad = 0.087; // camera rotation between keyframes, rad (5 deg)
  double keyframe_s = 0.5;     // longest time between keyframes, s
};

/// Builds the ground-truth-poses map of the dataset in `dir` with the scenario's map options;
/// writes map_gt_poses.ply, occupancy.pgm and map.json into `dir` and returns map.json's
/// content. Throws InputError when the dataset has no ground truth.
nlohmann::json buildDatasetMap(const Scenario& s, const std::string& dir, const DatasetMapOptions& o = {});

}  // namespace gf
