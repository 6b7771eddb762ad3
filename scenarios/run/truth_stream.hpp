// The body ground truth of a run, streamed (long runs: memory flat). Every sample goes to the
// TUM files (groundtruth.tum, ...; temporary names until commit()) and to the stillness
// detector; only a compact subset stays in memory for the evaluation: the two samples that
// bracket each noted time (camera frames, wheel samples: the estimate and baseline stamps, so
// the association of scenarios/eval interpolates exactly as with the full-rate truth) and the
// samples on a coarse grid (plots, other stamps).
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "estimator/io/tum_writer.hpp"
#include "scenarios/run/detection.hpp"

namespace gf {

struct TruthStreamOptions {
  TimeNs grid_ns = 50'000'000;  // a sample whose stamp is a multiple of this is kept, ns
};

class TruthStream {
 public:
  /// tum_paths: files that receive every sample (may be empty). Throws std::runtime_error on I/O.
  explicit TruthStream(const std::vector<std::string>& tum_paths, TruthStreamOptions opt = {});
  /// A stamp (s) whose bracketing truth samples are kept; stamps in increasing order.
  void noteTime(double t);
  /// The next truth samples (time order, after every earlier one).
  void add(const std::vector<StampedPose>& samples);
  /// Keeps what is still buffered and publishes the TUM files.
  void commit();
  /// The kept samples, sorted (complete after commit()).
  const std::vector<StampedPose>& compact() const { return compact_; }
  std::vector<StampedPose> takeCompact() { return std::move(compact_); }
  /// Ground-truth stillness windows over the full-rate stream (truthWindows("stationary")).
  std::vector<std::pair<double, double>> stillWindows() const { return still_.windows(); }
  std::size_t samples() const { return n_; }  // every sample seen

 private:
  struct Buffered {
    StampedPose p;
    bool keep = false;
  };
  void resolve();  // marks the brackets of the noted stamps the buffer covers
  void drop();     // moves samples no later stamp can need out of the buffer

  TruthStreamOptions opt_;
  std::vector<std::unique_ptr<TumWriter>> writers_;
  StillWindows still_;
  std::deque<Buffered> buf_;
  std::deque<double> stamps_;  // noted, brackets not marked yet
  double last_stamp_ = -1e300;
  std::vector<StampedPose> compact_;
  std::size_t n_ = 0;
};

}  // namespace gf
