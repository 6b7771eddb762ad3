#include "scenarios/run/map_eval.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <random>

#include <opencv2/imgcodecs.hpp>

#include "estimator/io/dataset_format.hpp"
#include "estimator/mapping/map_export.hpp"
#include "scenarios/eval/trajectory_eval.hpp"
#include "scenarios/run/metrics.hpp"
#include "scenarios/run/run_outputs.hpp"

namespace gf {
namespace fs = std::filesystem;
namespace {

// A map from the dataset's ground-truth poses fits the scenario's world (the dataset was
// recorded there) when its median error and completeness look like the live sim's.
constexpr double kWorldFitMedianM = 0.02, kWorldFitCompleteness = 0.5;

// Floor height: the most populated 2 cm height bin (the floor is the largest horizontal surface).
double floorHeight(const std::vector<MapPoint>& pts) {
  std::map<int, int> bins;
  for (const auto& p : pts) ++bins[static_cast<int>(std::floor(p.p.z() / 0.02f))];
  const auto best = std::max_element(bins.begin(), bins.end(),
                                     [](const auto& a, const auto& b) { return a.second < b.second; });
  return (best->first + 0.5) * 0.02;
}

nlohmann::json mapStats(const DenseMap& m) {
  const DenseMap::Stats s = m.stats();
  return {{"keyframes", s.keyframes}, {"voxels", s.voxels}, {"blocks", s.blocks},
          {"exported_points", m.points().size()}, {"moves", s.moves}, {"carved", s.carved},
          {"pruned", s.pruned}, {"refused", s.refused}, {"free_cells", s.free_cells},
          {"born_carved", s.born_carved}, {"memory_mb", s.memory_bytes / 1e6}};
}

std::vector<Eigen::Vector3d> toWorld(const std::vector<MapPoint>& pts, const eval::Sim3* align) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.push_back(align ? align->apply(p.p.cast<double>()) : p.p.cast<double>());
  return out;
}

}  // namespace

void writeMapOccupancy(const std::vector<MapPoint>& pts, const std::string& out_dir) {
  if (pts.empty()) return;
  OccupancySliceOptions so;
  const double floor = floorHeight(pts);
  so.floor_z_max = floor + 0.05;
  so.obstacle_z_min = floor + 0.10;
  so.obstacle_z_max = floor + 1.5;
  writeOccupancyPgm((fs::path(out_dir) / "occupancy.pgm").string(), pts, so);
}

namespace {

/// Persistent people ghosts of `map` against its people-free twin (map_eval.hpp).
nlohmann::json peopleGhosts(const std::vector<Eigen::Vector3d>& map, const std::vector<Eigen::Vector3d>& clean,
                            const std::vector<Eigen::Vector2d>& people, const MapEvalOptions& eo) {
  const MapAccuracy a = evaluateMap(map, pointsAsReference(clean), people, eo);
  return {{"points", a.points}, {"people_free_points", clean.size()}, {"ghost_points", a.ghosts},
          {"ghost_share", a.ghost_share}, {"off_people_free_share", a.outlier_share}};
}

}  // namespace

MapSession::MapSession(const Scenario& s, MeasurementSource& source)
    : source_(source), calib_(source.calibration()), mapper_(s.map, calib_.cam), gt_map_(s.map, calib_.cam),
      gt_clean_(s.map, calib_.cam) {
  mapper_.setFuseHook([this](TimeNs t, const RgbdFrame& f) { fuseTruth(gt_map_, t, f); });
  try {
    truth_ = std::make_unique<TruthScene>(s.sim);
  } catch (const std::exception& e) {
    world_error_ = e.what();
  }
  const bool people = truth_ && !truth_->peoplePath(0.0, 1.0).empty();
  if (people && source.simulator()) {
    source.simulator()->enableSegmentation(true);  // before the first next(): walker masks
    live_masks_ = true;
  } else if (people && !source.labelsPath().empty()) {
    const fs::path seg = fs::path(source.labelsPath()).parent_path() / dataset::kSegmentDir;
    if (fs::is_directory(seg)) segment_dir_ = seg.string();
  }
  if (live_masks_ || !segment_dir_.empty()) {
    clean_ = std::make_unique<KeyframeMapper>(s.map, calib_.cam);
    clean_->setFuseHook([this](TimeNs t, const RgbdFrame& f) { fuseTruth(gt_clean_, t, f); });
  }
}

MapSession::~MapSession() = default;

bool MapSession::peopleMask(TimeNs t, cv::Mat& mask) {
  if (live_masks_) return source_.simulator()->takeSegment(t, mask);
  mask = cv::imread((fs::path(segment_dir_) / dataset::imageName(t)).string(), cv::IMREAD_UNCHANGED);
  return !mask.empty();
}

void MapSession::afterFeed(const Measurement& m, const Estimator& est) {
  if (const auto* f = std::get_if<RgbdFrame>(&m)) {
    mapper_.addImage(*f);
    cv::Mat mask;
    if (clean_ && peopleMask(f->t_ns, mask)) clean_->addImage(maskedFrame(*f, mask));
    else if (clean_) ++masks_missing_;
  }
  if (est.timings().size() == processed_) return;
  processed_ = est.timings().size();
  const std::vector<Estimator::WindowFrame> window = est.windowFrames();
  if (mapper_.sync(window) > 0) peak_memory_ = std::max(peak_memory_, mapper_.map().stats().memory_bytes);
  if (clean_) clean_->sync(window);
}

void MapSession::fuseTruth(DenseMap& map, TimeNs t, const RgbdFrame& f) {
  const std::optional<Pose> T_w_b = source_.truthPose(toSec(t));  // no copy of the truth
  if (!T_w_b) return;
  const auto id = static_cast<std::uint64_t>(t);
  map.fuseKeyframe(id, f, *T_w_b * calib_.T_b_i * calib_.T_i_c);
  map.freeze(id);  // true poses never move
}

nlohmann::json MapSession::finish(const Scenario& s, const RunRecord& rec, const std::string& out_dir) {
  mapper_.sync({});  // the run is over: every pose is final
  if (clean_) clean_->sync({});
  const std::vector<MapPoint> est_pts = mapper_.map().points(), gt_pts = gt_map_.points();
  writePly((fs::path(out_dir) / "map.ply").string(), est_pts);
  if (!gt_pts.empty()) writePly((fs::path(out_dir) / "map_gt_poses.ply").string(), gt_pts);
  writeMapOccupancy(est_pts, out_dir);
  nlohmann::json j = {{"map_accuracy_m", nullptr}, {"map_completeness", nullptr}, {"map_ghost_share", nullptr}};
  nlohmann::json& d = j["map"];
  std::vector<double> ms = mapper_.fuseMs();
  d["estimated"] = mapStats(mapper_.map());
  d["ground_truth"] = mapStats(gt_map_);
  d["update_ms_p50"] = percentile(ms, 50);
  d["update_ms_p90"] = percentile(ms, 90);
  d["update_ms_max"] = percentile(ms, 100);
  d["peak_memory_mb"] = peak_memory_ / 1e6;
  try {
    eval::EvalOptions opt;
    opt.align = eval::parseAlignMode(s.checks.accuracy.align);
    const eval::EvalResult r = eval::evaluate(rec.truth, rec.estimate, opt);
    const std::vector<Eigen::Vector3d> est_w = toWorld(est_pts, &r.alignment), gt_w = toWorld(gt_pts, nullptr);
    const MapEvalOptions eo;
    std::vector<Eigen::Vector2d> people;
    if (truth_ && gradeAgainstWorld(s, rec, est_w, gt_w, j)) people = truth_->peoplePath(rec.sim_time_s, 0.1);
    else gradeAgainstGtMap(est_w, gt_w, j);
    if (clean_ && !people.empty()) {
      d["people_ghosts"] = {{"estimated_poses", peopleGhosts(est_w, toWorld(clean_->map().points(), &r.alignment), people, eo)},
                            {"ground_truth_poses", peopleGhosts(gt_w, toWorld(gt_clean_.points(), nullptr), people, eo)},
                            {"masks_missing", masks_missing_}};
    } else {
      d["people_ghosts"] = "not measured: needs walker masks (live sim with walkers, or a dataset recorded with --segment)";
    }
  } catch (const std::exception& e) {
    d["eval_error"] = e.what();
  }
  return j;
}

bool MapSession::gradeAgainstWorld(const Scenario& s, const RunRecord& rec, const std::vector<Eigen::Vector3d>& est_w,
                                   const std::vector<Eigen::Vector3d>& gt_w, nlohmann::json& j) {
  const MapEvalOptions eo;
  std::mt19937_64 rng(s.sim.seed);
  const int stride = std::max(1, eo.ray_stride_px * calib_.cam.width / 640);
  std::uniform_real_distribution<double> jitter(0.0, stride);
  std::vector<SurfacePoint> ref;
  for (const auto& kv : mapper_.keyframePoses()) {
    const std::optional<Pose> T_w_b = truthAt(rec.truth, toSec(kv.first));
    if (!T_w_b) continue;
    truth_->castView(*T_w_b * calib_.T_b_i * calib_.T_i_c, calib_.cam, stride, jitter(rng), jitter(rng),
                     s.map.depth_min_m, s.map.depth_max_m, ref);
  }
  ref = dedupReference(ref, eo.reference_cell_m);
  const std::vector<Eigen::Vector2d> people = truth_->peoplePath(rec.sim_time_s, 0.1);
  const MapAccuracy gt = evaluateMap(gt_w, ref, people, eo);
  nlohmann::json& d = j["map"];
  d["ground_truth_poses"] = gt.toJson();
  if (!source_.simulator() && (gt.median_m > kWorldFitMedianM || gt.completeness < kWorldFitCompleteness)) {
    d["reference"] = "ground-truth-poses map: the dataset's ground-truth map does not fit the scenario's world "
                     "(median " + std::to_string(gt.median_m) + " m, completeness " + std::to_string(gt.completeness) +
                     "): not recorded there";
    return false;
  }
  const MapAccuracy est = evaluateMap(est_w, ref, people, eo);
  j["map_accuracy_m"] = est.mean_m;
  j["map_completeness"] = est.completeness;
  j["map_ghost_share"] = est.ghost_share;
  d["reference"] = "true geometry (mj_ray into the scenario's world)";
  d["estimated_poses"] = est.toJson();
  d["walkers_samples"] = people.size();
  return true;
}

void MapSession::gradeAgainstGtMap(const std::vector<Eigen::Vector3d>& est_w, const std::vector<Eigen::Vector3d>& gt_w,
                                   nlohmann::json& j) const {
  nlohmann::json& d = j["map"];
  if (gt_w.empty()) {
    d["reference"] = "none: no ground truth (map accuracy not measured)" +
                     (world_error_.empty() ? std::string() : "; world: " + world_error_);
    return;
  }
  if (!d.contains("reference"))
    d["reference"] = "ground-truth-poses map (the scenario's world could not be loaded: " + world_error_ + ")";
  const MapAccuracy est = evaluateMap(est_w, dedupReference(pointsAsReference(gt_w), MapEvalOptions{}.reference_cell_m), {});
  j["map_accuracy_m"] = est.mean_m;
  j["map_completeness"] = est.completeness;
  d["estimated_poses"] = est.toJson();
}

std::unique_ptr<MapSession> makeMapSession(const Scenario& s, bool force, MeasurementSource& source) {
  if (!s.map.enabled && !force) return nullptr;
  return std::make_unique<MapSession>(s, source);
}

}  // namespace gf
