// Low-speed gating and NLOS rejection metrics of the GNSS fusion (gnss_eval.hpp).
#include "scenarios/run/gnss_eval.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "estimator/gnss_fusion/sat_screening.hpp"

namespace gf {
namespace {

nlohmann::json share(int num, int den) { return den > 0 ? nlohmann::json(double(num) / den) : nlohmann::json(); }

struct LowSpeedCounts {
  int epochs_total = 0;        // gnss_epoch events
  int no_truth = 0;            // outside the truth's span
  int before_init_slow = 0;    // slow epochs before the fusion ran (reported, not graded)
  int slow = 0, slow_gated = 0, slow_used = 0;  // fusion running, truth speed below the bound
  int fast = 0, fast_gated = 0;
};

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

nlohmann::json lowSpeedGatingMetrics(const std::vector<Event>& events, const std::vector<StampedPose>& truth,
                                     double lowspeed_mps) {
  LowSpeedCounts c;
  for (const auto& e : events) {
    const auto* ep = e.as<ev::GnssEpoch>();
    if (!ep) continue;
    ++c.epochs_total;
    const double v = truthHorizontalSpeed(truth, toSec(e.t_ns));
    if (v < 0) {
      ++c.no_truth;
      continue;
    }
    const bool slow = v < lowspeed_mps;
    const std::string& gated = ep->gated;
    if (gated == "not_initialized") {
      c.before_init_slow += slow;
      continue;
    }
    const bool speed_gated = gated == "lowspeed";
    // Gated means no pseudorange went in, not merely the estimator's label saying so.
    const bool none_used = ep->pr_used == 0;
    if (slow) {
      ++c.slow;
      c.slow_gated += speed_gated && none_used;
      c.slow_used += !none_used;
    } else {
      ++c.fast;
      c.fast_gated += speed_gated;
    }
  }
  return {{"lowspeed_gated_share", share(c.slow_gated, c.slow)},
          {"fast_gated_share", share(c.fast_gated, c.fast)},
          {"lowspeed", {{"truth_speed_max_mps", lowspeed_mps}, {"epochs_total", c.epochs_total},
                        {"epochs_without_truth", c.no_truth}, {"slow_epochs_before_init", c.before_init_slow},
                        {"slow_epochs", c.slow}, {"slow_gated", c.slow_gated},
                        {"slow_with_pseudoranges_used", c.slow_used},
                        {"fast_epochs", c.fast}, {"fast_gated", c.fast_gated}}}};
}

nlohmann::json nlosRejectionMetrics(const std::vector<Event>& events, const sim::GnssTruthLog* log) {
  nlohmann::json out = {{"nlos_rejected_share", nullptr}, {"los_rejected_share", nullptr}};
  if (!log || log->epochs.empty()) {
    out["nlos"] = {{"error", "no GNSS truth log (only a live simulator run has one)"}};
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
  out["nlos_rejected_share"] = share(nlos_rej, nlos);
  out["los_rejected_share"] = share(los_rej, los);
  out["nlos"] = {{"epochs_graded", graded}, {"epochs_skipped", skipped}, {"sat_epochs", nlos},
                 {"rejected", nlos_rej}, {"rejected_by_reason", by_reason},
                 {"los_sat_epochs", los}, {"los_rejected", los_rej}};
  return out;
}

}  // namespace gf
