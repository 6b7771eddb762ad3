// GNSS fusion metrics of a run (issue #8), measured from the estimator's events and the
// simulator's truth, never from estimator internals (docs/gnss-checks.md):
//  - low-speed gating: of the GNSS epochs the fusion processed while running (anchor filter /
//    factors could have been used: gnss_epoch.gated != "not_initialized") whose ground-truth
//    horizontal body speed is below the bound, the share with no GNSS measurement used
//    (gated = "lowspeed" and pr_used = 0);
//  - NLOS rejection: of the tracked NLOS satellite-epochs of the sim's truth log, at epochs
//    whose update ran (gated = "none"), the share with a gnss_satellite_rejected event;
//  - ENU drift: horizontal ENU error of the estimate vs local estimators (e.g. the no_gnss
//    variant) placed in ENU by their first pose only, over the common time span.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "estimator/io/tum.hpp"
#include "estimator/types/event.hpp"
#include "scenarios/core/scenario.hpp"
#include "scenarios/run/figures.hpp"
#include "sim/gnss/gnss_truth.hpp"

namespace gf {

using NamedTrajectories = std::vector<std::pair<std::string, std::vector<StampedPose>>>;

/// Ground-truth pose at t (s) interpolated between the two bracketing samples (truth sorted by
/// time); false outside the truth's span.
bool truthPoseAt(const std::vector<StampedPose>& truth, double t, Pose& out);

/// Horizontal speed (m/s) of the truth at t: central difference over [t - h, t + h] (clamped to
/// the truth's span); negative when the truth does not cover t.
double truthHorizontalSpeed(const std::vector<StampedPose>& truth, double t, double half_window_s = 0.05);

/// lowspeed_gated_share (empty: no such epoch), fast_gated_share (of the faster epochs, gated for
/// speed) and the counts; lowspeed_mps: truth speed bound.
LowSpeedFigures lowSpeedGatingMetrics(const std::vector<Event>& events, const std::vector<StampedPose>& truth,
                                      double lowspeed_mps);

/// nlos_rejected_share, los_rejected_share and counts (detail: by reason, the epochs skipped by
/// gating status). log null or empty: shares empty with `error`.
NlosFigures nlosRejectionMetrics(const std::vector<Event>& events, const sim::GnssTruthLog* log);

/// Horizontal errors of one trajectory against the truth at its stamps in [t0, t1] (s), after
/// mapping each position through p -> Rz(yaw) p + offset (empty values without a pose in the span).
struct HorizontalErrors {
  Measured rmse_m, final_m;
  int poses = 0;
};
HorizontalErrors horizontalErrors(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& traj,
                                  double t0, double t1, double yaw_rad, const Eigen::Vector3d& offset);

/// ENU drift comparison: the span is where the estimate's ENU trajectory, every named local
/// trajectory and the truth overlap; the locals are placed by their first pose (position + yaw
/// of the truth there). h_drift_pct = 100 * horizontal RMSE / distance travelled, of the
/// estimator and of each local; detail: {"span_s", "distance_m", "estimator": {...},
/// "baselines": {name: {...}}}.
CompareFigures enuDriftMetrics(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est_enu,
                               const NamedTrajectories& locals);

/// Horizontal ENU error growth over [t0, t1] (s): the error at the last pose at or before t1 minus
/// the one at the first pose at or after t0; every trajectory, the estimator's ENU one too, placed
/// by the truth position and yaw at its first pose in the window (its error there is 0, a perfect
/// start for all). growth_m of the estimator and of each local; detail (metrics.gnss.growth):
/// window_s, estimator / baselines.<name>: h_error_start_m, h_error_end_m, growth_m (null with an
/// error when no poses span the window); estimator.as_is: the same for the ENU trajectory
/// without placement.
CompareFigures errorGrowthMetrics(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est_enu,
                                  const NamedTrajectories& locals, double t0, double t1);

/// What counts as an outage in the sim's truth log.
struct OutageTruth {
  int max_sats = 3;                // at most this many signals reach the antenna
  double min_elevation_deg = 0;    // satellites below this elevation are not counted
  double min_outage_s = 3.0;       // shorter outages are counted, not graded
  double early_tolerance_s = 0;    // an event may precede its truth epoch by this much (a frame), s
};

/// Outage events vs the sim's truth: an outage is a run of epochs at which at most max_sats
/// tracked satellites at min_elevation_deg or higher reach the antenna (LOS or NLOS); those
/// shorter than min_outage_s are counted but not graded. For each graded outage, entry delay =
/// its gnss_degraded event (the first after the previous outage, up to this one's end) - its
/// first epoch, exit delay = the next gnss_recovered - the first epoch with enough satellites
/// again. entry/exit_delay_max_s (empty when nothing to grade or an event is missing),
/// entry/exit_delay_min_s (an event before its truth epoch gives a negative delay), the counts;
/// detail: the truth definition and the outages. log null or empty: empty values with `error`.
OutageFigures outageEventMetrics(const std::vector<Event>& events, const sim::GnssTruthLog* log,
                                 const OutageTruth& truth);

/// metrics.gnss of a GNSS scenario: the figures above (growth with a growth window), drift for
/// the baselines named by checks.gnss.drift_must_beat plus "no_gnss" when it ran.
GnssFigures gnssMetrics(const Scenario& s, const std::vector<Event>& events, const std::vector<StampedPose>& truth,
                        const std::vector<StampedPose>& est_enu, const NamedTrajectories& baselines);

}  // namespace gf
