// GNSS outage events against the simulator's truth (issue #8, docs/gnss-checks.md): when does
// the estimator say gnss_degraded / gnss_recovered, relative to the epochs at which fewer than
// a standalone fix's worth of satellites really reached the antenna?
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "scenarios/run/gnss_eval.hpp"

namespace gf {
namespace {

struct Outage {
  TimeNs start = 0;                 // first epoch with too few satellites
  std::optional<TimeNs> end;        // first epoch with enough again (none: lasts to the run's end)
};

int signalsReaching(const sim::GnssEpochTruth& ep, double min_el_rad) {
  int n = 0;
  for (const auto& s : ep.sats) n += s.tracked && s.path != sim::SignalPath::Blocked && s.el_rad >= min_el_rad;
  return n;
}

std::vector<Outage> truthOutages(const sim::GnssTruthLog& log, const OutageTruth& o) {
  std::vector<Outage> out;
  bool in = false;
  const double min_el = o.min_elevation_deg * M_PI / 180.0;
  for (const auto& ep : log.epochs) {
    const bool low = signalsReaching(ep, min_el) <= o.max_sats;
    if (low && !in) out.push_back({ep.t_ns, std::nullopt});
    if (!low && in) out.back().end = ep.t_ns;
    in = low;
  }
  return out;
}

nlohmann::json sec(TimeNs t) { return toSec(t); }

}  // namespace

OutageFigures outageEventMetrics(const std::vector<Event>& events, const sim::GnssTruthLog* log,
                                 const OutageTruth& truth) {
  const double min_outage_s = truth.min_outage_s;
  OutageFigures out;
  out.early_tolerance_s = truth.early_tolerance_s;
  out.detail = {{"truth_max_sats", truth.max_sats}, {"truth_min_elevation_deg", truth.min_elevation_deg},
                {"min_outage_s", min_outage_s}};
  if (!log || log->epochs.empty()) {
    out.error = "no GNSS truth log (only a live simulator run has one)";
    return out;
  }
  std::vector<TimeNs> degraded, recovered;
  for (const auto& e : events) {
    if (e.type == "gnss_degraded") degraded.push_back(e.t_ns);
    if (e.type == "gnss_recovered") recovered.push_back(e.t_ns);
  }
  const TimeNs min_ns = static_cast<TimeNs>(min_outage_s * 1e9);
  nlohmann::json list = nlohmann::json::array();
  std::optional<double> entry_max, exit_max, entry_min, exit_min;
  int graded = 0, short_ones = 0, missed = 0, unrecovered = 0, open_at_end = 0;
  std::vector<bool> degraded_matched(degraded.size(), false);
  TimeNs prev_end = std::numeric_limits<TimeNs>::min();
  for (const Outage& o : truthOutages(*log, truth)) {
    const TimeNs stop = o.end ? *o.end : log->epochs.back().t_ns;
    if (stop - o.start < min_ns) {  // too short for any hold-off: not graded
      ++short_ones;
      continue;
    }
    ++graded;
    nlohmann::json j = {{"start_s", sec(o.start)}, {"end_s", o.end ? sec(*o.end) : nlohmann::json()}};
    // Its gnss_degraded: the first one after the previous outage ended, up to this one's end.
    std::optional<TimeNs> d;
    for (std::size_t k = 0; k < degraded.size(); ++k)
      if (degraded[k] > prev_end && degraded[k] <= stop && !degraded_matched[k]) {
        d = degraded[k];
        degraded_matched[k] = true;
        break;
      }
    prev_end = stop;
    if (!d) {
      ++missed;
      j["degraded_s"] = nullptr;
      list.push_back(j);
      continue;
    }
    const double entry = toSec(*d - o.start);
    j["degraded_s"] = sec(*d);
    j["entry_delay_s"] = entry;
    entry_max = std::max(entry_max.value_or(entry), entry);
    entry_min = std::min(entry_min.value_or(entry), entry);
    if (!o.end) {
      ++open_at_end;
      list.push_back(j);
      continue;
    }
    const auto r = std::find_if(recovered.begin(), recovered.end(), [&](TimeNs t) { return t > *d; });
    if (r == recovered.end()) {
      ++unrecovered;
      j["recovered_s"] = nullptr;
    } else {
      const double exit = toSec(*r - *o.end);
      j["recovered_s"] = sec(*r);
      j["exit_delay_s"] = exit;
      exit_max = std::max(exit_max.value_or(exit), exit);
      exit_min = std::min(exit_min.value_or(exit), exit);
    }
    list.push_back(j);
  }
  int false_degraded = 0;
  for (bool m : degraded_matched) false_degraded += !m;
  if (missed == 0) out.entry_delay_max_s = entry_max;  // a miss: not measured
  if (unrecovered == 0) out.exit_delay_max_s = exit_max;
  out.entry_delay_min_s = entry_min;
  out.exit_delay_min_s = exit_min;
  out.graded = graded;
  out.missed = missed;
  out.not_recovered = unrecovered;
  out.degraded_outside_outages = false_degraded;
  out.detail["outages"] = list;
  out.detail["counts"] = {{"shorter_than_min", short_ones}, {"open_at_run_end", open_at_end},
                          {"degraded_events", degraded.size()}, {"recovered_events", recovered.size()}};
  return out;
}

}  // namespace gf
