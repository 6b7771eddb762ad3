#include "scenarios/run/detection.hpp"

#include <algorithm>
#include <cmath>

namespace gf {
namespace {

bool inside(const std::vector<std::pair<double, double>>& w, double t) {
  for (const auto& [a, b] : w)
    if (t >= a && t < b) return true;
  return false;
}

/// Per frame: was it flagged by the event?
std::vector<bool> flaggedFrames(const std::string& event, const std::vector<double>& frames,
                                const std::vector<Event>& events) {
  std::vector<bool> flag(frames.size(), false);
  std::vector<std::pair<double, double>> spans;
  double open = -1;
  for (const auto& e : events) {
    const double t = toSec(e.t_ns);
    if (e.type == event) {  // point event: the frame at (or right after) its time
      const auto it = std::lower_bound(frames.begin(), frames.end(), t - 1e-6);
      if (it != frames.end()) flag[std::size_t(it - frames.begin())] = true;
    } else if (e.type == event + "_start") {
      if (open < 0) open = t;
    } else if (e.type == event + "_end" && open >= 0) {
      spans.emplace_back(open, t);
      open = -1;
    }
  }
  if (open >= 0) spans.emplace_back(open, 1e300);
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (inside(spans, frames[i])) flag[i] = true;
  return flag;
}

}  // namespace

nlohmann::json DetectionResult::toJson() const {
  if (!missing.empty()) return {{"not_measured", missing}};
  const auto ratio = [](double v) { return v < 0 ? nlohmann::json() : nlohmann::json(v); };
  nlohmann::json lat = nlohmann::json::array();
  for (double l : event_latency_s) lat.push_back(ratio(l));
  return {{"truth_frames", truth_frames}, {"flagged_frames", flagged_frames}, {"hits", hits},
          {"false_alarms", false_alarms}, {"recall", ratio(recall)}, {"precision", ratio(precision)},
          {"false_alarm_rate", ratio(false_alarm_rate)}, {"latency_s", ratio(latency_s)},
          {"frames_not_graded", frames_not_graded}, {"truth_frames_not_graded", truth_frames_not_graded},
          {"frames_before_init", frames_before_init}, {"truth_frames_before_init", truth_frames_before_init},
          {"events", events}, {"events_detected", events_detected}, {"events_too_short", events_too_short},
          {"event_recall", ratio(event_recall)}, {"event_latency_s", lat}, {"false_events", false_events},
          {"false_events_per_min", ratio(false_events_per_min)}};
}

void StillWindows::add(const StampedPose& p) {
  if (has_prev_) {
    const double dt = p.t - prev_.t;
    if (dt > 0) {
      const double v = (p.T.p - prev_.T.p).norm() / dt;
      const double w_rate = Eigen::AngleAxisd(prev_.T.q.conjugate() * p.T.q).angle() / dt;
      const bool still = v < 0.01 && w_rate < 0.5 * M_PI / 180.0;
      if (still && open_ < 0) open_ = prev_.t;
      if (!still && open_ >= 0) {
        closed_.emplace_back(open_, p.t);
        open_ = -1;
      }
    }
  }
  prev_ = p;
  has_prev_ = true;
}

std::vector<std::pair<double, double>> StillWindows::windows() const {
  auto w = closed_;
  if (open_ >= 0) w.emplace_back(open_, prev_.t + 1e-9);
  return w;
}

std::vector<std::pair<double, double>> truthWindows(
    const std::string& truth, const std::vector<sim::FaultEvent>& faults,
    const std::vector<std::pair<double, double>>& still) {
  if (truth == "stationary") return still;
  std::vector<std::pair<double, double>> w;
  for (const auto& f : faults)
    if (f.type == truth) w.emplace_back(f.start_s, f.end_s);
  return w;
}

std::vector<std::pair<double, double>> truthWindows(const std::string& truth,
                                                    const std::vector<sim::FaultEvent>& faults,
                                                    const std::vector<StampedPose>& gt) {
  StillWindows still;
  if (truth == "stationary")
    for (const auto& p : gt) still.add(p);
  return truthWindows(truth, faults, still.windows());
}

namespace {

using Windows = std::vector<std::pair<double, double>>;

/// Truth windows of at least min_s; `too_short` counts the others.
Windows longEnough(const Windows& truth, double min_s, int& too_short) {
  Windows out;
  for (const auto& w : truth) {
    if (w.second - w.first >= min_s) out.push_back(w);
    else ++too_short;
  }
  return out;
}

/// The windows' parts from from_s on.
Windows clippedFrom(const Windows& truth, double from_s) {
  Windows out;
  for (const auto& [a, b] : truth)
    if (b > from_s) out.emplace_back(std::max(a, from_s), b);
  return out;
}

/// Per event: detected (>= half its frames flagged) and the first flagged frame's delay.
void gradeEvents(const Windows& ev, const std::vector<double>& frames, const std::vector<bool>& flag,
                 DetectionResult& r) {
  for (const auto& [a, b] : ev) {
    int n = 0, hit = 0;
    double first = -1;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (frames[i] < a || frames[i] >= b) continue;
      ++n;
      hit += flag[i];
      if (flag[i] && first < 0) first = frames[i] - a;
    }
    ++r.events;
    r.events_detected += n > 0 && 2 * hit >= n;
    r.event_latency_s.push_back(first);
  }
  if (r.events > 0) r.event_recall = double(r.events_detected) / r.events;
}

/// Runs of flagged graded frames that touch no truth window.
int falseEvents(const std::vector<double>& frames, const std::vector<bool>& flag, const std::vector<bool>& graded,
                const std::vector<bool>& is_truth) {
  int n = 0;
  bool open = false, touches = false;
  for (std::size_t i = 0; i <= frames.size(); ++i) {
    const bool on = i < frames.size() && graded[i] && flag[i];
    if (on) {
      touches = touches || is_truth[i];
      open = true;
      continue;
    }
    if (open && !touches) ++n;
    open = touches = false;
  }
  return n;
}

}  // namespace

DetectionResult gradeDetection(const DetectionSpec& spec, const std::vector<double>& frames,
                               const std::vector<Event>& events, const std::vector<std::pair<double, double>>& truth_in,
                               const GradingSpan& span) {
  DetectionResult r;
  const Windows truth = longEnough(truth_in, spec.minDuration(), r.events_too_short);
  const auto flag = flaggedFrames(spec.event, frames, events);
  std::vector<bool> graded(frames.size()), is_truth(frames.size());
  double outside_s = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    is_truth[i] = inside(truth, frames[i]);
    graded[i] = frames[i] >= span.from_s;
    if (!graded[i]) {
      ++r.frames_not_graded;
      r.truth_frames_not_graded += is_truth[i];
      continue;
    }
    if (span.init_s < 0 || frames[i] < span.init_s) {
      ++r.frames_before_init;
      r.truth_frames_before_init += is_truth[i];
    }
    r.truth_frames += is_truth[i];
    r.other_frames += !is_truth[i];
    r.flagged_frames += flag[i];
    r.hits += is_truth[i] && flag[i];
    r.false_alarms += !is_truth[i] && flag[i];
    if (!is_truth[i] && i + 1 < frames.size()) outside_s += frames[i + 1] - frames[i];
  }
  if (r.truth_frames) r.recall = double(r.hits) / r.truth_frames;
  if (r.flagged_frames) r.precision = double(r.hits) / r.flagged_frames;
  if (r.other_frames) r.false_alarm_rate = double(r.false_alarms) / r.other_frames;
  gradeEvents(clippedFrom(truth, span.from_s), frames, flag, r);
  for (const double l : r.event_latency_s) {  // worst first-detection latency over the events
    if (l < 0) {
      r.latency_s = -1;
      break;
    }
    r.latency_s = std::max(r.latency_s, l);
  }
  r.false_events = falseEvents(frames, flag, graded, is_truth);
  if (outside_s > 0) r.false_events_per_min = r.false_events / (outside_s / 60.0);
  return r;
}

}  // namespace gf
