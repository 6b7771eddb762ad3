// labels.csv computed while a run goes (long runs: memory flat). writeLabels
// (truth_labels.hpp) needs the whole physics-rate truth; LabelStream resolves the
// truth-dependent parts of each row (stationary, wheel slip) as soon as the truth at its stamp
// has arrived and keeps only a short buffer of truth samples. The fault-dependent parts are
// added by write(), with the final fault timeline. Same bytes as writeLabels for the same input.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "sim/dataset/truth_labels.hpp"

namespace gf::sim {

class LabelStream {
 public:
  explicit LabelStream(LabelOptions opt = {}) : opt_(opt) {}
  /// A labelled stamp (stream: 0 = wheel sample, 1 = camera frame). Stamps of one stream come
  /// in increasing order; a stamp may be older than truth already added, but not by more than
  /// buffer_s (throws std::logic_error: the caller noted it too late).
  void note(TimeNs t, int stream);
  /// The next body-truth / wheel-truth samples (time order, after every earlier one).
  void addTruth(const std::vector<TruthSample>& samples);
  void addWheelTruth(const std::vector<WheelTruthSample>& samples);
  /// Resolves what is left with the truth that arrived and writes labels.csv atomically.
  /// Throws std::runtime_error on I/O failure.
  void write(const std::string& path, const std::vector<FaultEvent>& faults);
  std::size_t rows() const { return rows_.size(); }

  static constexpr double buffer_s = 2.0;  // truth kept behind the newest sample, s

 private:
  struct Row {
    TimeNs t = 0;
    std::int8_t stream = 0;
    std::int8_t stationary = -1;  // -1: not resolved yet
    std::int8_t slipped = -1;
  };
  void resolve(Row& r, bool at_end) const;
  void resolvePending(bool at_end);
  void trim();

  LabelOptions opt_;
  std::vector<Row> rows_;
  std::deque<std::size_t> pending_;  // rows with a part not resolved
  std::deque<TruthSample> truth_;
  std::deque<WheelTruthSample> wheels_;
  bool dropped_truth_ = false;              // samples before truth_.front() were dropped
  std::optional<TimeNs> dropped_wheel_ns_;  // stamp of the last wheel sample dropped
  bool saw_wheels_ = false;  // wheel truth arrived: physical faults are labelled by it alone
};

}  // namespace gf::sim
