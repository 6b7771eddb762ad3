// Relative pose error (RPE) over distance segments and time deltas.
//
// For a pair (i, j): E = (Q_i⁻¹ Q_j)⁻¹ (P_i⁻¹ P_j), Q ground truth, P the (aligned) estimate;
// translation error ‖trans(E)‖ (m), rotation error = angle(E) (deg) — evo_rpe's
// translation_part / rotation_angle_deg, and the same norms as KITTI's devkit.
//
// Pairs are chosen on a monotone key along the matched ground truth: the travelled gt path
// length (distance segments, like evo's --pairs_from_reference, KITTI and OpenVINS) or the
// timestamp (time deltas):
//   FirstBeyond (default, KITTI/OpenVINS): for every start i, the first j with
//               key_j − key_i ≥ Δ; starts with no such j are skipped.
//   Nearest (evo_rpe --all_pairs): for every start i, the j whose key_j − key_i is closest to
//               Δ, kept when within ±rel_tol·Δ (evo's --delta_tol, default 0.1).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "estimator/io/tum.hpp"
#include "scenarios/eval/error_stats.hpp"

namespace gf::eval {

enum class RpeUnit { Metres, Seconds };
enum class RpePairing { FirstBeyond, Nearest };

std::string toString(RpeUnit unit);   // "m" / "s"
std::string toString(RpePairing p);   // "first_beyond" / "nearest"
RpePairing parseRpePairing(const std::string& name);  // throws InputError

struct RpeResult {
  RpeUnit unit = RpeUnit::Metres;
  double delta = 1.0;   // segment length (m) or time delta (s)
  ErrorStats trans_m;   // relative translation error, m
  ErrorStats rot_deg;   // relative rotation error, deg
};

/// Travelled path length at each pose, m (0 at the first).
std::vector<double> cumulativeDistance(const std::vector<StampedPose>& traj);

/// Index pairs (i, j), i < j, on a non-decreasing key; see the header comment.
std::vector<std::pair<std::size_t, std::size_t>> rpePairs(const std::vector<double>& key,
                                                          double delta, RpePairing pairing,
                                                          double rel_tol);

/// RPE of `est` against `gt` (matched, same size) for one delta.
RpeResult relativePoseError(const std::vector<StampedPose>& gt,
                            const std::vector<StampedPose>& est, RpeUnit unit, double delta,
                            RpePairing pairing, double rel_tol);

}  // namespace gf::eval
