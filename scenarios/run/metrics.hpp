// Metrics of a run: accuracy of a trajectory against ground truth, initialization from the
// events, latency percentiles (figures.hpp holds the structs).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "estimator/io/tum.hpp"
#include "estimator/types/event.hpp"
#include "scenarios/eval/trajectory_eval.hpp"
#include "scenarios/run/figures.hpp"

namespace gf {

/// The trajectory against ground truth under `align`: empty figures with eval_error set when it
/// cannot be evaluated (e.g. never initialized). When `result` is given it receives the full
/// evaluation.
AccuracyFigures accuracyMetrics(const std::vector<StampedPose>& gt, const std::vector<StampedPose>& est,
                                eval::AlignMode align, eval::EvalResult* result = nullptr);

/// The same trajectory under the 4-DoF (posyaw) and 6-DoF (se3) gauges side by side, for people:
/// {"posyaw": {ate_rmse_m, ate_rot_rmse_deg, drift_pct, alignment_rotation_leverage_deg,
/// alignment_ill_posed}, "se3": {...}}. `primary` is accuracyMetrics(gt, est, primary_mode),
/// already computed: that gauge is taken from it, not evaluated again.
nlohmann::json alignmentComparison(const std::vector<StampedPose>& gt, const std::vector<StampedPose>& est,
                                   const AccuracyFigures& primary, eval::AlignMode primary_mode);

/// Mode and time of the first "initialized" event; empty when none.
InitFigures initMetrics(const std::vector<Event>& events);

/// Visual factors back after a camera fault (#7): fault_end_s (end of the last of `windows`, s),
/// first_visual_solve_s (first solver event at or after it with landmarks > 0), delay_s; empty
/// (with reason) when there is no window, or no such solve before the run ends.
VisualRejoinFigures visualRejoinMetrics(const std::vector<Event>& events,
                                        const std::vector<std::pair<double, double>>& windows);

/// p-th percentile (0..100) by linear interpolation; NaN for an empty list.
double percentile(std::vector<double> v, double p);

}  // namespace gf
