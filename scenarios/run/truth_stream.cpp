#include "scenarios/run/truth_stream.hpp"

#include <algorithm>
#include <cmath>

namespace gf {

TruthStream::TruthStream(const std::vector<std::string>& tum_paths, TruthStreamOptions opt) : opt_(opt) {
  for (const auto& p : tum_paths) writers_.push_back(std::make_unique<TumWriter>(p));
}

void TruthStream::noteTime(double t) {
  if (t <= last_stamp_) return;  // already noted (or out of order: the earlier one covers it)
  stamps_.push_back(t);
  last_stamp_ = t;
}

void TruthStream::add(const std::vector<StampedPose>& samples) {
  for (const auto& s : samples) {
    for (auto& w : writers_) w->add(s);
    still_.add(s);
    const long long t_ns = std::llround(s.t * 1e9);
    buf_.push_back({s, n_ == 0 || (opt_.grid_ns > 0 && t_ns % opt_.grid_ns == 0)});
    ++n_;
  }
  resolve();
  drop();
}

void TruthStream::resolve() {
  const auto later = [](const Buffered& b, double t) { return b.p.t < t; };
  while (!stamps_.empty() && !buf_.empty() && buf_.back().p.t >= stamps_.front()) {
    const auto it = std::lower_bound(buf_.begin(), buf_.end(), stamps_.front(), later);
    it->keep = true;  // first sample at or after the stamp
    if (it != buf_.begin()) std::prev(it)->keep = true;  // last sample before it
    stamps_.pop_front();
  }
}

void TruthStream::drop() {
  // buf_[0] can still bracket a stamp only if no later sample lies before that stamp; every
  // future stamp is >= limit.
  const double limit = stamps_.empty() ? last_stamp_ : stamps_.front();
  while (buf_.size() >= 2 && buf_[1].p.t < limit) {
    if (buf_.front().keep) compact_.push_back(buf_.front().p);
    buf_.pop_front();
  }
}

void TruthStream::commit() {
  for (const auto& b : buf_) compact_.push_back(b.p);  // the tail (and a non-streaming source)
  buf_.clear();
  stamps_.clear();
  for (auto& w : writers_) w->commit();
}

}  // namespace gf
