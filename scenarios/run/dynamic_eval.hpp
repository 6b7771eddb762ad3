// Walking people (#7): the estimator's moving-consistency verdicts graded against the sim's
// moving-object masks (255 = walking person; live sim with segmentation, or a dataset recorded
// with --segment).
//
// After each processed frame the verdicts (Estimator::lastConsistencyVerdicts(): every landmark
// with an observation in that frame or judged by the check, with its newest observation) are
// matched against the mask of the observation's image: an observation is "on a person" when
// any mask pixel within margin_px (default 1) of its rounded pixel is non-zero. The 1-px margin
// takes the sub-pixel KLT position and corners on a walker's silhouette (which move with it).
//
// Counted per feature track (landmark id), the primary figure: a track is "on people" when a
// strict majority of its distinct evaluated observations are on the mask; "boundary" when not,
// but one of them is on or within band_px (default 10, the KLT half-window) of the mask (its
// patch holds a walker's silhouette, which it may follow); "static" otherwise. "Removed" when
// the check removed it at any frame. Per track because a track is what the solve sees and removal
// is once per track: per observation, a static track that lives 30 frames counts 30 times and
// a person track removed at its first judgement once. Per observation figures (each judged
// observation of the frame just processed, counted once) are reported too.
// people_removed_share / static_removed_share / boundary_removed_share = removed / tracks that
// reached the solve (FeatureVerdict::in_solve at some frame, or removed by the check before it).
// Tracks that never did (front-end drops: flow-back, RANSAC, KLT loss; landmarks never
// initialised) are dropped_before_solve; *_any_stage_share = (removed + dropped_before_solve) /
// all graded tracks. Also per track: whether the check ever judged it.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "estimator/backend/estimator.hpp"
#include "scenarios/core/scenario.hpp"
#include "scenarios/run/checks.hpp"
#include "scenarios/run/figures.hpp"
#include "scenarios/run/source.hpp"

namespace gf {

/// True when a non-zero pixel of `mask` (CV_8UC1) lies within margin_px (Chebyshev) of the
/// rounded (u, v), px. Outside the image: false.
bool onMask(const cv::Mat& mask, double u, double v, int margin_px);

/// Counting of verdicts against masks (no I/O).
class DynamicFeatureCounter {
 public:
  explicit DynamicFeatureCounter(int margin_px = 1, int band_px = 10) : margin_px_(margin_px), band_px_(band_px) {}
  /// Verdicts of the frame at frame_t_ns (ns); `masks` by image time (observations of images
  /// without a mask are counted as such and not graded).
  void add(TimeNs frame_t_ns, const std::vector<FeatureVerdict>& verdicts, const std::map<TimeNs, cv::Mat>& masks);
  /// metrics.dynamic: people_removed_share, static_removed_share (per track that reached the
  /// solve, null without such tracks), people_removed_of_judged_share, *_any_stage_share,
  /// tracks.{people,static}.{tracks,removed,judged,in_solve,dropped_before_solve},
  /// observations.{people,static}.{judged,removed,removed_share}, frames, observations_without_mask.
  nlohmann::json toJson() const;
  /// The shares the checks read, with toJson() as their detail.
  DynamicFigures figures() const;

 private:
  struct Sums {
    int tracks = 0, removed = 0, judged = 0, in_solve = 0, dropped_before_solve = 0;
  };
  struct TrackSums {
    Sums people, stat, boundary;
  };
  TrackSums sums() const;
  struct Track {
    int on = 0, off = 0;       // distinct evaluated observations on / off the mask
    int near = 0;              // of the off ones: within band_px of the mask
    TimeNs last_t = -1;        // newest counted observation (verdicts repeat across frames)
    int max_obs = 0;           // most window observations seen
    bool in_solve = false;     // entered a solve (initialised, enough observations)
    bool judged = false, removed = false;
  };
  struct ObsCount {
    int n = 0, removed = 0;
  };
  int margin_px_, band_px_;
  std::map<int, Track> tracks_;
  ObsCount obs_people_, obs_static_;
  std::size_t frames_ = 0, without_mask_ = 0;
};

/// One run's evaluation: keeps the recent walker masks, grades the verdicts of each newly
/// processed frame.
class DynamicEval {
 public:
  /// live: take masks from the simulator (segmentation enabled here, before the first next());
  /// segment_dir: read <dir>/<t_ns>.png (replayed dataset). Neither: every frame counts as
  /// without mask. `blocked`: why no masks can be had (e.g. taken by the map session), or "".
  DynamicEval(MeasurementSource& source, std::string segment_dir, std::string blocked);
  void afterFeed(const Measurement& m, const Estimator& est);
  DynamicFigures finish() const;

 private:
  MeasurementSource& source_;
  std::string segment_dir_, blocked_;
  bool live_ = false;
  std::map<TimeNs, cv::Mat> masks_;  // the most recent kKeepMasks images
  DynamicFeatureCounter counter_;
  std::size_t processed_ = 0;        // estimator frames seen
};

/// A session when the scenario has checks.dynamic_features; null otherwise. map_session: the
/// dense-map evaluation also wants the live masks (it takes them: reported as not measured).
std::unique_ptr<DynamicEval> makeDynamicEval(const Scenario& s, MeasurementSource& source, bool map_session);

/// The checks.dynamic_features results on metrics.dynamic (an empty share fails, with detail;
/// d empty: not evaluated).
void dynamicFeatureChecks(const DynamicFeaturesCheck& c, const std::optional<DynamicFigures>& d,
                          std::vector<CheckResult>& out);

}  // namespace gf
