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
  return {{"truth_frames", truth_frames}, {"flagged_frames", flagged_frames}, {"hits", hits},
          {"false_alarms", false_alarms}, {"recall", recall}, {"precision", precision},
          {"false_alarm_rate", false_alarm_rate},
          {"latency_s", latency_s < 0 ? nlohmann::json() : nlohmann::json(latency_s)}};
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

DetectionResult gradeDetection(const DetectionSpec& spec, const std::vector<double>& frames,
                               const std::vector<Event>& events,
                               const std::vector<std::pair<double, double>>& truth) {
  DetectionResult r;
  const auto flag = flaggedFrames(spec.event, frames, events);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const bool is_truth = inside(truth, frames[i]);
    r.truth_frames += is_truth;
    r.other_frames += !is_truth;
    r.flagged_frames += flag[i];
    r.hits += is_truth && flag[i];
    r.false_alarms += !is_truth && flag[i];
  }
  r.recall = r.truth_frames ? double(r.hits) / r.truth_frames : 0.0;
  r.precision = r.flagged_frames ? double(r.hits) / r.flagged_frames : 0.0;
  r.false_alarm_rate = r.other_frames ? double(r.false_alarms) / r.other_frames : 0.0;
  for (const auto& [a, b] : truth) {  // worst first-detection latency over the windows
    double first = -1;
    for (std::size_t i = 0; i < frames.size() && first < 0; ++i)
      if (frames[i] >= a && frames[i] < b && flag[i]) first = frames[i] - a;
    if (first < 0) { r.latency_s = -1; break; }
    r.latency_s = std::max(r.latency_s, first);
  }
  return r;
}

}  // namespace gf
