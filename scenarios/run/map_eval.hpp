// Dense colour map in a scenario run (#10): the map built alongside the estimator (estimated
// keyframe poses), a second map from the same keyframes at ground-truth camera poses, and both
// graded against the sim's true static geometry:
//   accuracy     for each map point, the distance to the nearest true surface (point-to-plane
//                to the nearest reference sample, never less than point-to-point minus the
//                reference spacing), m; mean / median / p90;
//   completeness share of the true surface seen by the keyframes (within the map's depth range)
//                that has a map point within 5 cm;
//   ghosts       share of map points > 10 cm from any static surface, above the floor and
//                within 0.3 m of a walker's body (0.25 m radius) anywhere on its walking path.
//   people ghosts (pose-independent, docs/mapping.md) when the walkers' pixels are known (live
//                sim with people, or a dataset recorded with --segment): the same map rebuilt
//                from the same keyframes and poses with those pixels masked out; a persistent
//                ghost is a final map point > 10 cm from every point of that people-free map,
//                above the floor and within 0.55 m of a walker's path.
// The estimated map is compared after the trajectory alignment of the ATE (scenario align).
// Without the true geometry (a replayed dataset whose ground-truth-poses map does not fit the
// scenario's world) the estimated map is graded against the ground-truth-poses map instead.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "estimator/backend/estimator.hpp"
#include "estimator/mapping/keyframe_mapper.hpp"
#include "scenarios/core/scenario.hpp"
#include "scenarios/run/map_eval_truth.hpp"
#include "scenarios/run/source.hpp"

namespace gf {

struct RunRecord;

struct MapEvalOptions {
  double completeness_radius_m = 0.05;  // true surface counted as mapped within this, m
  double reference_cell_m = 0.01;       // reference samples deduplicated on this grid, m
  double reference_spacing_m = 0.02;    // point-to-plane trusted within this of a sample, m
  double search_radius_m = 0.30;        // accuracy capped here (no surface nearer), m
  double outlier_m = 0.10;              // a point farther than this from any surface, m
  double person_reach_m = 0.55;         // walker radius 0.25 m + 0.3 m
  double floor_z_m = 0.10;              // ghosts are above this height (world z), m
  int ray_stride_px = 8;                // reference ray grid at 640x480 (scaled), jittered
};

struct MapAccuracy {
  std::size_t points = 0, reference = 0;
  double mean_m = 0, median_m = 0, p90_m = 0, completeness = 0;
  double outlier_share = 0;  // > outlier_m from every true surface
  std::size_t ghosts = 0;
  double ghost_share = 0;
  nlohmann::json toJson() const;
};

/// Grades map points (world of the reference) against reference surface samples; `people`
/// are walker positions (x, y) along their paths (may be empty).
MapAccuracy evaluateMap(const std::vector<Eigen::Vector3d>& map, const std::vector<SurfacePoint>& ref,
                        const std::vector<Eigen::Vector2d>& people, const MapEvalOptions& o = {});

/// Deduplicates reference samples on a grid of `cell_m` (keeps the first of each cell).
std::vector<SurfacePoint> dedupReference(const std::vector<SurfacePoint>& ref, double cell_m);

/// occupancy.pgm in out_dir from map points (floor = the most populated 2 cm height bin).
void writeMapOccupancy(const std::vector<MapPoint>& pts, const std::string& out_dir);

/// Map points as reference samples (no normals: point-to-point), e.g. a ground-truth-poses map.
std::vector<SurfacePoint> pointsAsReference(const std::vector<Eigen::Vector3d>& pts);

/// The frame with the masked pixels (mask != 0, dilated by dilate_px) made "unknown" for the
/// map: depth 1 mm, below any depth range (no points, no carving, no free space behind).
RgbdFrame maskedFrame(const RgbdFrame& f, const cv::Mat& mask, int dilate_px = 3);

class MapSession {
 public:
  MapSession(const Scenario& s, MeasurementSource& source);
  ~MapSession();
  /// After the estimator took measurement m: buffer images, follow the window.
  void afterFeed(const Measurement& m, const Estimator& est);
  /// Writes map.ply (estimator world), map_gt_poses.ply (sim world), occupancy.pgm into
  /// out_dir and returns the metrics (map_accuracy_m, map_completeness, map: details).
  nlohmann::json finish(const Scenario& s, const RunRecord& rec, const std::string& out_dir);

 private:
  void fuseTruth(DenseMap& map, TimeNs t, const RgbdFrame& f);
  bool peopleMask(TimeNs t, cv::Mat& mask);
  /// Grades against the scenario's world into j; false (nothing graded but the ground-truth
  /// map) when a replayed dataset does not fit that world.
  bool gradeAgainstWorld(const Scenario& s, const RunRecord& rec, const std::vector<Eigen::Vector3d>& est_w,
                         const std::vector<Eigen::Vector3d>& gt_w, nlohmann::json& j);
  void gradeAgainstGtMap(const std::vector<Eigen::Vector3d>& est_w, const std::vector<Eigen::Vector3d>& gt_w,
                         nlohmann::json& j) const;

  MeasurementSource& source_;
  Calibration calib_;
  std::unique_ptr<TruthScene> truth_;   // null when the scenario's world cannot be loaded
  std::string world_error_;
  std::string segment_dir_;             // dataset segment/ folder (replay), empty otherwise
  bool live_masks_ = false;             // the live sim renders walker masks
  KeyframeMapper mapper_;
  std::unique_ptr<KeyframeMapper> clean_;  // walkers masked out (people ghosts); may be null
  DenseMap gt_map_;
  DenseMap gt_clean_;                   // ground-truth poses, walkers masked out
  std::size_t masks_missing_ = 0;       // frames without a walker mask (clean_ set)
  std::size_t processed_ = 0;  // estimator frames seen (sync only after a new one)
  std::size_t peak_memory_ = 0;
};

/// A session when the scenario's map.enabled or `force` (--map); null otherwise.
std::unique_ptr<MapSession> makeMapSession(const Scenario& s, bool force, MeasurementSource& source);

}  // namespace gf
