// Trajectory evaluation against ground truth: association by timestamp, alignment, ATE and
// RPE, following evo's definitions.
//
//   ATE (evo_ape): after aligning the estimate (alignment.hpp), translation error
//     ‖p_gt − p_aligned‖ (m) and rotation error angle(R_gtᵀ R_aligned) (deg) per matched pose;
//     reported as rmse/mean/median/std/min/max.
//   RPE (evo_rpe with pairs from the reference; see rpe.hpp for the pairing rules) over
//     distance segments (m) and time deltas (s), computed on the aligned estimate (alignment
//     only matters through the SIM3 scale: RPE is invariant to a rigid alignment).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "estimator/io/tum.hpp"
#include "scenarios/eval/alignment.hpp"
#include "scenarios/eval/error_stats.hpp"
#include "scenarios/eval/rpe.hpp"

namespace gf::eval {

struct EvalOptions {
  double max_dt = 0.01;                          // s, max |t_est − t_gt| for a match
  AlignMode align = AlignMode::SE3;              // evo_ape -a by default
  std::vector<double> rpe_distances{1, 2, 5, 10};  // m, segment lengths along the gt path
  std::vector<double> rpe_deltas_s{1.0};         // s, time deltas
  RpePairing rpe_pairing = RpePairing::FirstBeyond;  // KITTI/OpenVINS; Nearest = evo all_pairs
  double rpe_rel_tol = 0.1;                      // relative delta tolerance (Nearest only)
  double degenerate_extent_m = 0.01;             // m, below: rotation from orientations (SE3/POSYAW)
  // The fit is ill-posed when its rotation is poorly determined: rotating by atan(residual RMS /
  // the truth's spread about the least-determined axis) costs no more than the residual itself
  // (SE3/SIM3: the whole residual against the spread across the principal direction, so a
  // straight route leaves the roll about it free; POSYAW: the horizontal residual against the
  // horizontal spread about the centroid). Above this, deg: ill-posed.
  double ill_posed_leverage_deg = 3.0;
};

struct EvalResult {
  EvalOptions options;             // the options used
  std::size_t gt_poses = 0;        // poses in the gt trajectory
  std::size_t est_poses = 0;       // poses in the estimate
  std::size_t matched = 0;         // estimate poses with a gt pose within max_dt
  std::size_t interpolated = 0;    // of those, gt interpolated between two samples
  double gt_length_m = 0.0;        // path length of the whole gt trajectory, m
  double matched_length_m = 0.0;   // gt path length over the matched span, m
  double matched_duration_s = 0.0; // time from the first to the last matched pose, s

  Sim3 alignment;                  // p_gt ≈ s R p_est + t
  bool rotation_from_orientations = false;  // degenerate geometry: see evaluate()
  double rotation_leverage_deg = 0;  // see EvalOptions::ill_posed_leverage_deg (0 for NONE or
                                     // a rotation from the orientations)
  bool alignment_ill_posed = false;  // rotation_leverage_deg above the bound: the fit may have
                                     // absorbed error; the rotation ATE means nothing
  ErrorStats ate_trans_m;          // ATE translation, m
  ErrorStats ate_rot_deg;          // ATE rotation, deg
  std::vector<RpeResult> rpe;      // distance segments first, then time deltas

  std::vector<StampedPose> gt_matched;   // gt at the matched estimate times
  std::vector<StampedPose> est_aligned;  // matched estimate after alignment (for plots)

  nlohmann::json toJson() const;
  /// Human-readable multi-line table.
  std::string table() const;
};

/// Evaluate `est` against `gt` (each sorted by time, as readTum returns them). Alignment as
/// evo's (Umeyama on positions), except when the ground truth is a point or a straight line
/// (second principal extent < EvalOptions::degenerate_extent_m): positions then leave a rotation
/// undetermined (evo returns an arbitrary one, e.g. 40-150 deg "rotation errors" for a parked
/// robot), so the SE3/POSYAW rotation comes from the orientations (alignFromOrientations) and
/// rotation_from_orientations is set. SIM3 and NONE are never changed. Throws
/// InputError for invalid options or fewer than 3 matched poses (no overlap).
EvalResult evaluate(const std::vector<StampedPose>& gt, const std::vector<StampedPose>& est,
                    const EvalOptions& options = {});

}  // namespace gf::eval
