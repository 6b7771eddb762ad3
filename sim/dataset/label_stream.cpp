#include "sim/dataset/label_stream.hpp"

#include <algorithm>
#include <stdexcept>

#include "estimator/io/atomic_file.hpp"

namespace gf::sim {

void LabelStream::note(TimeNs t, int stream) {
  const bool truth_gone = dropped_truth_ && !truth_.empty() && t < truth_.front().t_ns;
  const bool wheels_gone = dropped_wheel_ns_ && t - toNs(opt_.wheel_period_s) < *dropped_wheel_ns_;
  if (truth_gone || wheels_gone)
    throw std::logic_error("LabelStream: stamp " + std::to_string(t) +
                           " ns is older than the truth kept (noted too late)");
  rows_.push_back({t, static_cast<std::int8_t>(stream)});
  resolve(rows_.back(), false);
  if (rows_.back().stationary < 0 || rows_.back().slipped < 0) pending_.push_back(rows_.size() - 1);
}

void LabelStream::addTruth(const std::vector<TruthSample>& samples) {
  truth_.insert(truth_.end(), samples.begin(), samples.end());
  resolvePending(false);
  trim();
}

void LabelStream::addWheelTruth(const std::vector<WheelTruthSample>& samples) {
  wheels_.insert(wheels_.end(), samples.begin(), samples.end());
  saw_wheels_ = saw_wheels_ || !samples.empty();
  resolvePending(false);
  trim();
}

// stationary: the last body-truth sample at or before t (none: not stationary), known once a
// sample at or after t has arrived. slipped: any wheel-truth sample in (t - period, t], known
// once a wheel sample at or after t has arrived. at_end: with whatever arrived.
void LabelStream::resolve(Row& r, bool at_end) const {
  if (r.stationary < 0 && (at_end || (!truth_.empty() && truth_.back().t_ns >= r.t))) {
    auto it = std::upper_bound(truth_.begin(), truth_.end(), r.t,
                               [](TimeNs x, const TruthSample& s) { return x < s.t_ns; });
    r.stationary = it != truth_.begin() && stillSample(*std::prev(it), opt_);
  }
  if (r.slipped < 0 && (at_end || (!wheels_.empty() && wheels_.back().t_ns >= r.t))) {
    const TimeNs t0 = r.t - toNs(opt_.wheel_period_s);
    auto it = std::upper_bound(wheels_.begin(), wheels_.end(), t0,
                               [](TimeNs x, const WheelTruthSample& w) { return x < w.t_ns; });
    bool slipped = false;
    for (; it != wheels_.end() && it->t_ns <= r.t && !slipped; ++it)
      slipped = wheelSlipped(*it, opt_.slip_mps);
    r.slipped = slipped;
  }
}

void LabelStream::resolvePending(bool at_end) {
  std::deque<std::size_t> still;
  for (std::size_t i : pending_) {
    resolve(rows_[i], at_end);
    if (rows_[i].stationary < 0 || rows_[i].slipped < 0) still.push_back(i);
  }
  pending_.swap(still);
}

// Keeps buffer_s of truth behind the newest sample (stamps noted a little late still find
// theirs) and everything a pending row may need.
void LabelStream::trim() {
  TimeNs keep = truth_.empty() ? 0 : truth_.back().t_ns - toNs(buffer_s);
  if (!wheels_.empty()) keep = std::min(keep, wheels_.back().t_ns - toNs(buffer_s));
  if (!pending_.empty()) keep = std::min(keep, rows_[pending_.front()].t - toNs(opt_.wheel_period_s));
  // The sample just before `keep` stays: it is the "at or before" sample of a stamp at keep.
  while (truth_.size() > 1 && truth_[1].t_ns <= keep) {
    truth_.pop_front();
    dropped_truth_ = true;
  }
  while (!wheels_.empty() && wheels_.front().t_ns < keep) {
    dropped_wheel_ns_ = wheels_.front().t_ns;
    wheels_.pop_front();
  }
}

void LabelStream::write(const std::string& path, const std::vector<FaultEvent>& faults) {
  resolvePending(true);
  std::vector<std::size_t> order(rows_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return rows_[a].t != rows_[b].t ? rows_[a].t < rows_[b].t : rows_[a].stream < rows_[b].stream;
  });
  writeFileAtomically(path, [&](std::ostream& o) {
    o << labelsHeader();
    for (std::size_t i : order) {
      const Row& r = rows_[i];
      const double t_s = toSec(r.t);
      writeLabelRow(o, r.t, r.stream, r.stationary == 1, r.slipped == 1 || wheelFaultAt(t_s, faults, saw_wheels_),
                    cameraDegradedAt(t_s, faults));
    }
  });
}

}  // namespace gf::sim
