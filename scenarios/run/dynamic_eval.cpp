#include "scenarios/run/dynamic_eval.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include "estimator/io/dataset_format.hpp"

namespace gf {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kKeepMasks = 48;  // > window + merged frames: older observations graded too

nlohmann::json share(int num, int den) { return den > 0 ? nlohmann::json(double(num) / den) : nlohmann::json(); }

}  // namespace

bool onMask(const cv::Mat& mask, double u, double v, int margin_px) {
  if (mask.empty() || mask.type() != CV_8UC1 || !std::isfinite(u) || !std::isfinite(v)) return false;
  const long x = std::lround(u), y = std::lround(v);
  for (long yy = std::max(0L, y - margin_px); yy <= std::min<long>(mask.rows - 1, y + margin_px); ++yy)
    for (long xx = std::max(0L, x - margin_px); xx <= std::min<long>(mask.cols - 1, x + margin_px); ++xx)
      if (mask.at<unsigned char>(static_cast<int>(yy), static_cast<int>(xx)) != 0) return true;
  return false;
}

void DynamicFeatureCounter::add(TimeNs frame_t_ns, const std::vector<FeatureVerdict>& verdicts,
                                const std::map<TimeNs, cv::Mat>& masks) {
  ++frames_;
  for (const FeatureVerdict& v : verdicts) {
    Track& tr = tracks_[v.id];
    tr.max_obs = std::max(tr.max_obs, v.n_obs);
    tr.judged = tr.judged || v.judged;
    tr.removed = tr.removed || v.dynamic;
    tr.in_solve = tr.in_solve || v.in_solve;
    if (v.t_ns == tr.last_t) continue;  // this observation was graded at an earlier frame
    tr.last_t = v.t_ns;
    const auto m = masks.find(v.t_ns);
    if (m == masks.end()) {
      ++without_mask_;
      continue;
    }
    const bool on = onMask(m->second, v.u, v.v, margin_px_);
    ++(on ? tr.on : tr.off);
    if (!on && onMask(m->second, v.u, v.v, band_px_)) ++tr.near;
    if (v.t_ns != frame_t_ns || !v.judged) continue;  // per observation: judged, of this frame
    ObsCount& c = on ? obs_people_ : obs_static_;
    ++c.n;
    c.removed += v.dynamic ? 1 : 0;
  }
}

DynamicFeatureCounter::TrackSums DynamicFeatureCounter::sums() const {
  TrackSums out;
  Sums &people = out.people, &stat = out.stat, &boundary = out.boundary;
  for (const auto& [id, t] : tracks_) {
    if (t.on + t.off == 0) continue;  // never graded (no mask)
    Sums& s = 2 * t.on > t.on + t.off ? people : (t.on + t.near > 0 ? boundary : stat);
    ++s.tracks;
    s.removed += t.removed;
    s.judged += t.judged;
    // Reached the solve: entered one, or would have but the check removed it first.
    s.in_solve += t.in_solve || t.removed;
    s.dropped_before_solve += !t.removed && !t.in_solve;
  }
  return out;
}

DynamicFigures DynamicFeatureCounter::figures() const {
  const TrackSums t = sums();
  DynamicFigures f;
  if (t.people.in_solve > 0) f.people_removed_share = double(t.people.removed) / t.people.in_solve;
  if (t.stat.in_solve > 0) f.static_removed_share = double(t.stat.removed) / t.stat.in_solve;
  f.people_removed = t.people.removed;
  f.people_in_solve = t.people.in_solve;
  f.static_removed = t.stat.removed;
  f.static_in_solve = t.stat.in_solve;
  f.detail = toJson();
  return f;
}

nlohmann::json DynamicFeatureCounter::toJson() const {
  const TrackSums t = sums();
  const Sums &people = t.people, &stat = t.stat, &boundary = t.boundary;
  const auto sums = [](const Sums& s) {
    return nlohmann::json{{"tracks", s.tracks}, {"removed", s.removed}, {"judged", s.judged},
                          {"in_solve", s.in_solve}, {"dropped_before_solve", s.dropped_before_solve}};
  };
  const auto obs = [](const ObsCount& c) {
    return nlohmann::json{{"judged", c.n}, {"removed", c.removed}, {"removed_share", share(c.removed, c.n)}};
  };
  return {{"unit", "track"}, {"margin_px", margin_px_}, {"band_px", band_px_},
          {"people_removed_share", share(people.removed, people.in_solve)},
          {"static_removed_share", share(stat.removed, stat.in_solve)},
          {"people_removed_of_judged_share", share(people.removed, people.judged)},
          {"people_removed_any_stage_share", share(people.removed + people.dropped_before_solve, people.tracks)},
          {"static_removed_any_stage_share", share(stat.removed + stat.dropped_before_solve, stat.tracks)},
          {"boundary_removed_share", share(boundary.removed, boundary.in_solve)},
          {"tracks", {{"people", sums(people)}, {"static", sums(stat)}, {"boundary", sums(boundary)}}},
          {"observations", {{"people", obs(obs_people_)}, {"static", obs(obs_static_)}}},
          {"frames", frames_}, {"observations_without_mask", without_mask_}};
}

DynamicEval::DynamicEval(MeasurementSource& source, std::string segment_dir, std::string blocked)
    : source_(source), segment_dir_(std::move(segment_dir)), blocked_(std::move(blocked)) {
  live_ = blocked_.empty() && segment_dir_.empty() && source.simulator();
  if (live_) source.simulator()->enableSegmentation(true);  // before the first next()
}

void DynamicEval::afterFeed(const Measurement& m, const Estimator& est) {
  if (!blocked_.empty()) return;
  if (const auto* f = std::get_if<RgbdFrame>(&m)) {
    cv::Mat mask;
    if (live_) source_.simulator()->takeSegment(f->t_ns, mask);
    else if (!segment_dir_.empty())
      mask = cv::imread((fs::path(segment_dir_) / dataset::imageName(f->t_ns)).string(), cv::IMREAD_UNCHANGED);
    if (!mask.empty()) masks_[f->t_ns] = mask;
    while (masks_.size() > kKeepMasks) masks_.erase(masks_.begin());
  }
  if (est.timings().size() == processed_) return;
  processed_ = est.timings().size();
  counter_.add(est.timings().back().t_ns, est.lastConsistencyVerdicts(), masks_);
}

DynamicFigures DynamicEval::finish() const {
  if (blocked_.empty()) return counter_.figures();
  DynamicFigures f;
  f.error = blocked_;
  f.detail = {{"error", blocked_}, {"people_removed_share", nullptr}, {"static_removed_share", nullptr}};
  return f;
}

std::unique_ptr<DynamicEval> makeDynamicEval(const Scenario& s, MeasurementSource& source, bool map_session) {
  if (!s.checks.dynamic_features.enabled()) return nullptr;
  std::string seg, blocked;
  if (source.simulator() && map_session)
    blocked = "the live walker masks go to the dense-map evaluation (--map or map.enabled): run without it";
  if (!source.simulator() && !source.labelsPath().empty()) {
    const fs::path p = fs::path(source.labelsPath()).parent_path() / dataset::kSegmentDir;
    if (fs::is_directory(p)) seg = p.string();
  }
  if (!source.simulator() && seg.empty()) blocked = "no walker masks: a dataset recorded without --segment";
  return std::make_unique<DynamicEval>(source, seg, blocked);
}

void dynamicFeatureChecks(const DynamicFeaturesCheck& c, const std::optional<DynamicFigures>& d,
                          std::vector<CheckResult>& out) {
  const auto bound = [&](const char* metric, const char* group, const Measured& v, int removed, int in_solve,
                         double b, bool lower) {
    CheckResult r{std::string("dynamic_features.") + metric, toJson(v), b, false, ""};
    r.better = lower ? "higher" : "lower";
    if (d && !d->error.empty()) {  // no walker masks to grade against
      out.push_back(notMeasured(r.name, b, d->error));
      out.back().better = r.better;
      return;
    }
    const std::string counts = fmt::format("{} of {} {} tracks that reached the solve removed", removed, in_solve, group);
    if (!v) {
      r.detail = "not measured (" + (!d ? std::string("no metrics.dynamic") : counts) + ")";
    } else {
      r.passed = lower ? *v >= b : *v <= b;
      r.detail = fmt::format("{:.3f} {} {:.3f} ({})", *v, lower ? (r.passed ? ">=" : "<") : (r.passed ? "<=" : ">"), b,
                             counts);
    }
    out.push_back(r);
  };
  const DynamicFigures none;
  const DynamicFigures& f = d ? *d : none;
  if (c.people_removed_min >= 0)
    bound("people_removed_share", "people", f.people_removed_share, f.people_removed, f.people_in_solve,
          c.people_removed_min, true);
  if (c.static_removed_max >= 0)
    bound("static_removed_share", "static", f.static_removed_share, f.static_removed, f.static_in_solve,
          c.static_removed_max, false);
}

}  // namespace gf
