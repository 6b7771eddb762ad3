// The estimator's events of a run, streamed: every event is written to events.jsonl as it
// comes (under a temporary name until commit(), so an interrupted run leaves no half file),
// and only the events the evaluation reads stay in memory. The per-frame bookkeeping events
// (solver, features, keyframe, motion, marginalize: ~75 per second, the bulk of a long run)
// are counted and written, not kept, unless a detection check grades them.
#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "estimator/io/atomic_stream.hpp"
#include "estimator/types/event.hpp"

namespace gf {

class EventLog {
 public:
  /// path: events.jsonl (one Event::toJson() per line). graded: event types that detection
  /// checks read (each kept with its _start/_end forms). Throws std::runtime_error on I/O.
  EventLog(const std::string& path, const std::vector<std::string>& graded);
  /// Writes the event's line; keeps it when the evaluation needs it.
  void add(Event e);
  /// Publishes events.jsonl (AtomicOfstream::commit).
  void commit() { out_.commit(); }
  /// Events kept for the evaluation, in arrival order.
  const std::vector<Event>& kept() const { return kept_; }
  std::vector<Event> takeKept() { return std::move(kept_); }
  std::size_t count() const { return count_; }  // every event written

  /// The per-frame event types that are written but not kept.
  static const std::set<std::string>& perFrameTypes();

 private:
  AtomicOfstream out_;
  std::set<std::string> keep_anyway_;  // per-frame types named by a detection check
  std::vector<Event> kept_;
  std::size_t count_ = 0;
};

}  // namespace gf
