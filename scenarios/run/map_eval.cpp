#include "scenarios/run/map_eval.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <random>

#include "estimator/mapping/map_export.hpp"
#include "scenarios/eval/trajectory_eval.hpp"
#include "scenarios/run/metrics.hpp"
#include "scenarios/run/run_outputs.hpp"

namespace gf {
namespace fs = std::filesystem;
namespace {

/// Body truth at time t (s), interpolated; none when t lies outside or in a gap > 50 ms.
std::optional<Pose> truthAt(const std::vector<StampedPose>& truth, double t) {
  const auto it = std::lower_bound(truth.begin(), truth.end(), t,
                                   [](const StampedPose& p, double x) { return p.t < x; });
  if (it == truth.end()) return std::nullopt;
  if (it->t == t || it == truth.begin()) {
    if (std::fabs(it->t - t) > 0.05) return std::nullopt;
    return it->T;
  }
  const auto prev = std::prev(it);
  if (it->t - prev->t > 0.05) return std::nullopt;
  return interpolate(prev->T, it->T, (t - prev->t) / (it->t - prev->t));
}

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
          {"pruned", s.pruned}, {"refused", s.refused}, {"memory_mb", s.memory_bytes / 1e6}};
}

std::vector<Eigen::Vector3d> toWorld(const std::vector<MapPoint>& pts, const eval::Sim3* align) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.push_back(align ? align->apply(p.p.cast<double>()) : p.p.cast<double>());
  return out;
}

}  // namespace

MapSession::MapSession(const Scenario& s, MeasurementSource& source)
    : source_(source), calib_(source.calibration()), mapper_(s.map, calib_.cam), gt_map_(s.map, calib_.cam) {
  mapper_.setFuseHook([this](TimeNs t, const RgbdFrame& f) { fuseTruth(t, f); });
}

MapSession::~MapSession() = default;

void MapSession::afterFeed(const Measurement& m, const Estimator& est) {
  if (const auto* f = std::get_if<RgbdFrame>(&m)) mapper_.addImage(*f);
  if (est.timings().size() == processed_) return;
  processed_ = est.timings().size();
  if (mapper_.sync(est.windowFrames()) > 0)
    peak_memory_ = std::max(peak_memory_, mapper_.map().stats().memory_bytes);
}

void MapSession::fuseTruth(TimeNs t, const RgbdFrame& f) {
  const std::optional<Pose> T_w_b = truthAt(source_.truth(), toSec(t));
  if (!T_w_b) return;
  gt_map_.fuseKeyframe(gt_keyframes_, f, *T_w_b * calib_.T_b_i * calib_.T_i_c);
  gt_map_.freeze(gt_keyframes_++);  // true poses never move
}

nlohmann::json MapSession::finish(const Scenario& s, const RunRecord& rec, const std::string& out_dir) {
  mapper_.sync({});  // the run is over: every pose is final
  const std::vector<MapPoint> est_pts = mapper_.map().points(), gt_pts = gt_map_.points();
  writePly((fs::path(out_dir) / "map.ply").string(), est_pts);
  if (!gt_pts.empty()) writePly((fs::path(out_dir) / "map_gt_poses.ply").string(), gt_pts);
  nlohmann::json j = {{"map_accuracy_m", nullptr}, {"map_completeness", nullptr}, {"map_ghost_share", nullptr}};
  nlohmann::json& d = j["map"];
  if (!est_pts.empty()) {
    OccupancySliceOptions so;
    const double floor = floorHeight(est_pts);
    so.floor_z_max = floor + 0.05;
    so.obstacle_z_min = floor + 0.10;
    so.obstacle_z_max = floor + 1.5;
    writeOccupancyPgm((fs::path(out_dir) / "occupancy.pgm").string(), est_pts, so);
  }
  std::vector<double> ms = mapper_.fuseMs();
  d["estimated"] = mapStats(mapper_.map());
  d["ground_truth"] = mapStats(gt_map_);
  d["update_ms_p50"] = percentile(ms, 50);
  d["update_ms_p90"] = percentile(ms, 90);
  d["update_ms_max"] = percentile(ms, 100);
  d["peak_memory_mb"] = peak_memory_ / 1e6;
  try {
    const MapEvalOptions eo;
    TruthScene truth(s.sim);
    std::mt19937_64 rng(s.sim.seed);
    const int stride = std::max(1, eo.ray_stride_px * calib_.cam.width / 640);
    std::uniform_real_distribution<double> jitter(0.0, stride);
    std::vector<SurfacePoint> ref;
    for (const auto& kv : mapper_.keyframePoses()) {
      const std::optional<Pose> T_w_b = truthAt(rec.truth, toSec(kv.first));
      if (!T_w_b) continue;
      truth.castView(*T_w_b * calib_.T_b_i * calib_.T_i_c, calib_.cam, stride, jitter(rng), jitter(rng),
                     s.map.depth_min_m, s.map.depth_max_m, ref);
    }
    ref = dedupReference(ref, eo.reference_cell_m);
    const std::vector<Eigen::Vector2d> people = truth.peoplePath(rec.sim_time_s, 0.1);
    eval::EvalOptions opt;
    opt.align = eval::parseAlignMode(s.checks.accuracy.align);
    const eval::EvalResult r = eval::evaluate(rec.truth, rec.estimate, opt);
    const MapAccuracy est = evaluateMap(toWorld(est_pts, &r.alignment), ref, people, eo);
    const MapAccuracy gt = evaluateMap(toWorld(gt_pts, nullptr), ref, people, eo);
    j["map_accuracy_m"] = est.mean_m;
    j["map_completeness"] = est.completeness;
    j["map_ghost_share"] = est.ghost_share;
    d["estimated_poses"] = est.toJson();
    d["ground_truth_poses"] = gt.toJson();
    d["walkers_samples"] = people.size();
  } catch (const std::exception& e) {
    d["eval_error"] = e.what();
  }
  return j;
}

std::unique_ptr<MapSession> makeMapSession(const Scenario& s, bool force, MeasurementSource& source) {
  if (!s.map.enabled && !force) return nullptr;
  return std::make_unique<MapSession>(s, source);
}

}  // namespace gf
