// Low-speed gating and NLOS rejection metrics of the GNSS fusion (gnss_eval.hpp).
#include "scenarios/run/gnss_eval.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "estimator/gnss_fusion/sat_screening.hpp"

namespace gf {
namespace {

Measured share(int num, int den) { return den > 0 ? Measured(double(num) / den) : Measured(); }

}  // namespace

bool truthPoseAt(const std::vector<StampedPose>& truth, double t, Pose& out) {
  if (truth.empty() || t < truth.front().t || t > truth.back().t) return false;
  const auto hi = std::lower_bound(truth.begin(), truth.end(), t,
                                   [](const StampedPose& p, double v) { return p.t < v; });
  if (hi == truth.begin() || hi->t == t) {
    out = hi->T;
    return true;
  }
  const auto lo = hi - 1;
  const double dt = hi->t - lo->t;
  out = interpolate(lo->T, hi->T, dt > 0 ? (t - lo->t) / dt : 0.0);
  return true;
}

double truthHorizontalSpeed(const std::vector<StampedPose>& truth, double t, double half_window_s) {
  if (truth.size() < 2 || t < truth.front().t || t > truth.back().t) return -1;
  const double a = std::max(truth.front().t, t - half_window_s);
  const double b = std::min(truth.back().t, t + half_window_s);
  Pose pa, pb;
  if (!(b > a) || !truthPoseAt(truth, a, pa) || !truthPoseAt(truth, b, pb)) return -1;
  return (pb.p - pa.p).head<2>().norm() / (b - a);
}

LowSpeedFigures lowSpeedGatingMetrics(const std::vector<Event>& events, const std::vector<StampedPose>& truth,
                                      double lowspeed_mps) {
  LowSpeedFigures c;
  c.truth_speed_max_mps = lowspeed_mps;
  for (const auto& e : events) {
    const auto* ep = e.as<ev::GnssEpoch>();
    if (!ep) continue;
    ++c.epochs_total;
    const double v = truthHorizontalSpeed(truth, toSec(e.t_ns));
    if (v < 0) {
      ++c.epochs_without_truth;
      continue;
    }
    const bool slow = v < lowspeed_mps;
    if (ep->gated == "not_initialized") {
      c.slow_epochs_before_init += slow;  // reported, not graded: nothing is fused yet
      continue;
    }
    const bool speed_gated = ep->gated == "lowspeed";
    // Gated means no pseudorange went in, not merely the estimator's label saying so.
    const bool none_used = ep->pr_used == 0;
    if (slow) {
      ++c.slow_epochs;
      c.slow_gated += speed_gated && none_used;
      c.slow_with_pseudoranges_used += !none_used;
    } else {
      ++c.fast_epochs;
      c.fast_gated += speed_gated;
    }
  }
  c.lowspeed_gated_share = share(c.slow_gated, c.slow_epochs);
  c.fast_gated_share = share(c.fast_gated, c.fast_epochs);
  return c;
}

NlosFigures nlosRejectionMetrics(const std::vector<Event>& events, const sim::GnssTruthLog* log) {
  NlosFigures out;
  if (!log || log->epochs.empty()) {
    out.error = "no GNSS truth log (only a live simulator run has one)";
    return out;
  }
  std::map<TimeNs, std::string> gated;
  std::map<std::tuple<TimeNs, std::string, int>, std::string> rejected;  // (t, sys, prn) -> reason
  for (const auto& e : events) {
    if (const auto* ep = e.as<ev::GnssEpoch>()) gated[e.t_ns] = ep->gated;
    if (const auto* r = e.as<ev::GnssSatelliteRejected>()) rejected[{e.t_ns, r->sys, r->prn}] = r->reason;
  }
  int nlos = 0, nlos_rej = 0, los = 0, los_rej = 0, graded = 0;
  std::map<std::string, int> by_reason, skipped;
  for (const auto& ep : log->epochs) {
    const auto g = gated.find(ep.t_ns);
    const std::string status = g == gated.end() ? "not_processed" : g->second;
    if (status != "none") {
      ++skipped[status];
      continue;
    }
    ++graded;
    for (const auto& s : ep.sats) {
      if (!s.tracked || s.path == sim::SignalPath::Blocked) continue;
      const auto r = rejected.find({ep.t_ns, gnss_fusion::systemLetter(s.sys), s.prn});
      const bool rej = r != rejected.end();
      if (s.path == sim::SignalPath::NLOS) {
        ++nlos;
        nlos_rej += rej;
        if (rej) ++by_reason[r->second];
      } else {
        ++los;
        los_rej += rej;
      }
    }
  }
  out.nlos_rejected_share = share(nlos_rej, nlos);
  out.los_rejected_share = share(los_rej, los);
  out.sat_epochs = nlos;
  out.rejected = nlos_rej;
  out.los_sat_epochs = los;
  out.los_rejected = los_rej;
  out.detail = {{"epochs_graded", graded}, {"epochs_skipped", skipped}, {"rejected_by_reason", by_reason}};
  return out;
}

}  // namespace gf
