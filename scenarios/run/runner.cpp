#include "scenarios/run/calibration_outputs.hpp"
#include "scenarios/run/runner.hpp"

#include <chrono>
#include <filesystem>

#include "estimator/backend/estimator.hpp"
#include "estimator/baselines/baseline.hpp"
#include "estimator/baselines/gnss_baselines.hpp"
#include "estimator/gnss/geodesy.hpp"
#include "estimator/gnss/rinex_nav.hpp"
#include "estimator/io/atomic_file.hpp"
#include "estimator/io/strict_yaml.hpp"
#include "scenarios/core/data_paths.hpp"
#include "scenarios/run/dynamic_eval.hpp"
#include "scenarios/run/map_eval.hpp"
#include "scenarios/run/event_log.hpp"
#include "scenarios/run/progress.hpp"
#include "scenarios/run/run_outputs.hpp"
#include "scenarios/run/sim_truth.hpp"
#include "scenarios/run/sim_truth_stream.hpp"
#include "scenarios/run/truth_stream.hpp"
#include "scenarios/run/variants.hpp"
#include "sim/dataset/dataset_writer.hpp"

namespace gf {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// GNSS: the scenario's broadcast ephemerides and the world's geodetic origin (the world frame
// is ENU about it), for the GNSS fusion and the GNSS baselines. nav is null without GNSS (and
// for a nominal constellation, not handed over yet).
struct GnssSetup {
  std::shared_ptr<const gnss::NavData> nav;
  Eigen::Vector3d origin_ecef = Eigen::Vector3d::Zero();  // m
};

GnssSetup gnssSetup(const Scenario& s) {
  GnssSetup g;
  const sim::GnssSimConfig& c = s.sim.gnss;
  if (!c.enabled || c.constellation != "broadcast" || c.nav_path.empty()) return g;
  g.nav = std::make_shared<const gnss::NavData>(gnss::readRinexNav(c.nav_path));
  double lat = c.origin_lat_deg, lon = c.origin_lon_deg, h = c.origin_height_m;
  if (c.truth_log && (c.truth_log->origin_lat_deg != 0 || c.truth_log->origin_lon_deg != 0))
    lat = c.truth_log->origin_lat_deg, lon = c.truth_log->origin_lon_deg, h = c.truth_log->origin_height_m;
  g.origin_ecef = gnss::geodeticToEcef({lat * M_PI / 180.0, lon * M_PI / 180.0, h});
  return g;
}

Eigen::Vector3d antennaInImu(const EstimatorOptions& o) {
  const auto& a = o.gnss.antenna_in_imu_m;
  return Eigen::Vector3d(a[0], a[1], a[2]);
}

std::string estimatorConfigPath(const Scenario& s) {
  const fs::path p(s.estimator_config);
  return p.is_absolute() ? p.string() : assetPath(s.estimator_config);
}

/// Drives the source to its end, feeding every consumer; returns wall time in the source.
double drive(MeasurementSource& source, const std::function<void(const Measurement&)>& consume,
             bool progress, const std::string& label) {
  ProgressBar bar(label, progress);
  std::vector<Measurement> batch;
  double source_ms = 0;
  for (;;) {
    batch.clear();
    const auto t0 = Clock::now();
    const bool more = source.next(batch);
    source_ms += msSince(t0);
    if (!more) break;
    for (const auto& m : batch) consume(m);
    bar.update(source.progress(), "");
  }
  bar.done();
  return source_ms;
}

std::vector<sim::TruthSample> toTruthSamples(const std::vector<StampedPose>& truth) {
  std::vector<sim::TruthSample> out;
  out.reserve(truth.size());
  for (const auto& p : truth) {
    sim::TruthSample s;
    s.t_ns = toNs(p.t);
    s.T_w_b = p.T;
    out.push_back(s);
  }
  return out;
}

/// Event types the detection and visual-rejoin checks grade (kept in memory by the EventLog).
std::vector<std::string> gradedEvents(const Scenario& s) {
  std::vector<std::string> out;
  for (const auto& d : s.checks.detections) out.push_back(d.event);
  if (s.checks.visual_rejoin.enabled()) out.emplace_back(ev::Solver::kType);
  return out;
}

/// The TUM files that receive the full-rate body truth: groundtruth.tum, and for GNSS
/// scenarios groundtruth_enu.tum (the world frame is ENU about the geodetic origin).
std::vector<std::string> truthPaths(const Scenario& s, const std::string& dir) {
  const fs::path d(dir);
  std::vector<std::string> out{(d / "groundtruth.tum").string()};
  if (s.sim.gnss.enabled && !fs::exists(d / "groundtruth_enu.tum")) out.push_back((d / "groundtruth_enu.tum").string());
  return out;
}

/// Camera frames and wheel samples: the stamps of the estimate and of the baselines.
void noteTruthStamp(const Measurement& m, TruthStream& truth) {
  if (const auto* f = std::get_if<RgbdFrame>(&m)) truth.noteTime(toSec(f->t_ns));
  else if (const auto* w = std::get_if<WheelSample>(&m)) truth.noteTime(toSec(w->t_ns));
}

/// The live simulator's audit, or what a recorded dataset says of it (validity.json).
RunValidity runValidity(const Scenario& s, MeasurementSource& source) {
  if (source.simulator()) return judgeRun(source.simulator()->physicsAudit(), s.sim);
  return source.validityPath().empty() ? RunValidity{} : readValidity(source.validityPath());
}

void writeValidity(const std::string& dir, const RunValidity& v) {
  writeFileAtomically((fs::path(dir) / "validity.json").string(),
                      [&](std::ostream& o) { o << toJson(v).dump(2) << "\n"; });
}

/// The dataset's truth files (full rate) after a run with --record.
void finishRecording(const Scenario& scenario, MeasurementSource& source, sim::DatasetWriter& writer,
                     const std::string& dir, const sim::LabelTimes& label_times,
                     const std::vector<sim::FaultEvent>& faults, const RunValidity& validity) {
  if (source.simulator()) writer.writeTruth(source.simulator()->truth());
  else writer.writeTruth(toTruthSamples(source.truth()));
  writer.writeFaults(faults);
  if (source.simulator()) writeSimTruth(dir, *source.simulator(), label_times, true);
  if (source.simulator()) writeValidity(dir, validity);
  if (scenario.sim.gnss.truth_log) writer.writeGnssTruth(*scenario.sim.gnss.truth_log);
  writer.finish();
}

}  // namespace

RunOutput runScenario(const Scenario& scenario, MeasurementSource& source, const RunOptions& opts) {
  fs::create_directories(opts.out_dir);
  const EstimatorOptions est_opts =
      loadEstimatorOptions(estimatorConfigPath(scenario), scenario.estimator_overrides);
  Estimator estimator(est_opts, source.calibration());
  const GnssSetup gnss_setup = gnssSetup(scenario);
  if (gnss_setup.nav) estimator.setGnssNavigation(gnss_setup.nav);
  std::vector<std::unique_ptr<Baseline>> baselines;
  std::vector<std::pair<std::string, std::unique_ptr<Estimator>>> variants;
  if (opts.baselines)
    for (const auto& name : scenario.baselines) {
      if (!isEstimatorVariant(name)) {
        baselines.push_back(makeBaseline(name, source.calibration()));
        if (auto* g = dynamic_cast<GnssBaseline*>(baselines.back().get()); g && gnss_setup.nav)
          g->setNavigation(gnss_setup.nav, gnss_setup.origin_ecef, antennaInImu(est_opts));
        continue;
      }
      auto sets = scenario.estimator_overrides;
      for (const auto& o : variantOverrides(name)) sets.push_back(o);
      variants.emplace_back(name, std::make_unique<Estimator>(
                                      loadEstimatorOptions(estimatorConfigPath(scenario), sets),
                                      source.calibration()));
      if (gnss_setup.nav) variants.back().second->setGnssNavigation(gnss_setup.nav);
    }
  std::unique_ptr<sim::DatasetWriter> writer;
  if (!opts.record_dir.empty())
    writer = std::make_unique<sim::DatasetWriter>(opts.record_dir, source.calibration());

  std::unique_ptr<MapSession> map = makeMapSession(scenario, opts.map, source);  // null when off
  auto dyn = makeDynamicEval(scenario, source, map != nullptr);  // null without checks.dynamic_features
  RunRecord rec;
  // Long runs: events and ground truth go to disk as they come; only compact data stays.
  EventLog events((fs::path(opts.out_dir) / "events.jsonl").string(), gradedEvents(scenario));
  TruthStream truth(truthPaths(scenario, opts.out_dir));
  std::vector<StampedPose> new_truth;
  sim::LabelTimes label_times;  // rows of labels.csv (live sim, history kept)
  // Live sim and nothing needs the whole truth history: stream it (the simulator forgets it).
  std::unique_ptr<SimTruthSink> sink;
  if (source.simulator() && !writer && !map) sink = std::make_unique<SimTruthSink>(opts.out_dir, source.trueCalibration());
  const auto wall0 = Clock::now();
  rec.source_ms = drive(source, [&](const Measurement& m) {
    if (writer) writer->write(m);
    if (sink) sink->note(m);
    else if (source.simulator()) noteLabelTime(m, label_times);
    noteTruthStamp(m, truth);
    if (const auto* f = std::get_if<RgbdFrame>(&m)) rec.camera_frames.push_back(toSec(f->t_ns));
    const auto t0 = Clock::now();
    estimator.feed(m);
    rec.estimator_ms += msSince(t0);
    if (map) map->afterFeed(m, estimator);
    if (dyn) dyn->afterFeed(m, estimator);
    for (auto& e : estimator.drainEvents()) events.add(std::move(e));
    for (auto& b : baselines) b->feed(m);
    for (auto& v : variants) {
      v.second->feed(m);
      v.second->drainEvents();
    }
    rec.sim_time_s = toSec(timeOf(m));
    if (sink) return sink->pull(*source.simulator(), truth);
    new_truth.clear();
    source.takeTruth(new_truth, false);
    truth.add(new_truth);
  }, opts.progress, scenario.name);
  rec.wall_ms = msSince(wall0);
  for (auto& e : estimator.drainEvents()) events.add(std::move(e));
  writeCalibrationOutputs(opts.out_dir, estimator);
  new_truth.clear();
  if (sink) sink->finish(*source.simulator(), truth);  // also labels.csv and faults.jsonl
  else source.takeTruth(new_truth, true);
  truth.add(new_truth);
  truth.commit();
  events.commit();

  rec.truth = truth.takeCompact();
  rec.still_windows = truth.stillWindows();
  rec.faults = source.faults();
  rec.fault_timeline = source.hasFaultTimeline();
  rec.realism = source.realism();
  rec.validity = runValidity(scenario, source);
  rec.event_count = events.count();
  rec.events = events.takeKept();
  for (const auto& [t, T] : estimator.trajectory()) rec.estimate.push_back({toSec(t), T});
  if (gnss_setup.nav)
    for (const auto& [t, T] : estimator.trajectoryEnu(gnss_setup.origin_ecef)) rec.estimate_enu.push_back({toSec(t), T});
  for (const auto& ft : estimator.timings()) rec.timings.push_back(ft);
  // Baselines report the IMU frame; the ground truth is the body frame: T_w_b = T_w_i * T_i_b.
  const Pose T_i_b = source.calibration().T_b_i.inverse();
  for (auto& b : baselines) {
    std::vector<StampedPose> traj = b->trajectory();
    for (auto& p : traj) p.T = p.T * T_i_b;
    rec.baselines.emplace_back(b->name(), std::move(traj));
  }
  for (auto& [name, est] : variants) {
    std::vector<StampedPose> traj;
    for (const auto& [t, T] : est->trajectory()) traj.push_back({toSec(t), T});
    rec.baselines.emplace_back(name, std::move(traj));
    if (!gnss_setup.nav) continue;  // GNSS: also "<name>_enu", the variant's ENU trajectory (checks.gnss)
    traj.clear();
    for (const auto& [t, T] : est->trajectoryEnu(gnss_setup.origin_ecef)) traj.push_back({toSec(t), T});
    if (!traj.empty()) rec.baselines.emplace_back(name + "_enu", std::move(traj));
  }
  if (writer) finishRecording(scenario, source, *writer, opts.record_dir, label_times, rec.faults, rec.validity);
  // Cheap truth files in the run folder; labels.csv also grades label-truth detections.
  if (source.simulator() && !sink) writeSimTruth(opts.out_dir, *source.simulator(), label_times, false);
  const std::string labels = source.simulator() ? (fs::path(opts.out_dir) / "labels.csv").string()
                                                : source.labelsPath();
  if (!labels.empty()) rec.labels = readFrameLabels(labels);
  rec.estimator_config = toJson(est_opts);
  if (map) rec.map_metrics = map->finish(scenario, rec, opts.out_dir);
  if (dyn) rec.dynamic = dyn->finish();
  return writeRunOutputs(scenario, rec, opts);
}

void recordDataset(const Scenario& scenario, MeasurementSource& source, const std::string& dir,
                   bool progress, bool segment, int png_compression) {
  sim::Simulator* sim = source.simulator();
  if (segment && !sim) throw InputError("record --segment: segmentation needs the live simulator");
  if (segment) sim->enableSegmentation(true);
  sim::DatasetWriterOptions wo;
  wo.png_compression = png_compression;
  sim::DatasetWriter writer(dir, source.calibration(), wo);
  sim::LabelTimes times;
  cv::Mat mask;
  drive(source, [&](const Measurement& m) {
    noteLabelTime(m, times);
    const auto* frame = std::get_if<RgbdFrame>(&m);
    if (segment && frame && sim->takeSegment(frame->t_ns, mask)) writer.write(*frame, mask);
    else writer.write(m);
  }, progress, scenario.name);
  writer.writeTruth(toTruthSamples(source.truth()));
  writer.writeFaults(source.faults());
  if (sim) writeSimTruth(dir, *sim, times, true);  // faults.jsonl again, with params and truth
  if (sim) writeValidity(dir, runValidity(scenario, source));
  if (scenario.sim.gnss.truth_log) writer.writeGnssTruth(*scenario.sim.gnss.truth_log);
  writer.finish();
}

}  // namespace gf
