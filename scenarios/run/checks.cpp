#include "scenarios/run/checks.hpp"

#include <algorithm>
#include <initializer_list>

#include <fmt/format.h>

#include "scenarios/run/dynamic_eval.hpp"

namespace gf {
namespace {

/// value <= bound, where a missing (null) value fails.
CheckResult upperBound(const std::string& name, const nlohmann::json& value, double bound,
                       const std::string& unit) {
  CheckResult r{name, value, bound, false, ""};
  if (!value.is_number()) {
    r.detail = "not measured (" + std::string(value.is_null() ? "null" : value.dump()) + ")";
    return r;
  }
  const double v = value.get<double>();
  r.passed = v <= bound;
  r.detail = fmt::format("{:.4g} {} {} {:.4g} {}", v, unit, r.passed ? "<=" : ">", bound, unit);
  return r;
}

nlohmann::json field(const nlohmann::json& j, const char* key) {
  return j.contains(key) ? j.at(key) : nlohmann::json();
}

/// value >= bound, where a missing (null) value fails; `counts` explains the share.
CheckResult lowerBound(const std::string& name, const nlohmann::json& value, double bound,
                       const std::string& counts) {
  CheckResult r{name, value, bound, false, ""};
  if (!value.is_number()) {
    r.detail = "not measurable (" + counts + ")";
    return r;
  }
  r.passed = value.get<double>() >= bound;
  r.detail = fmt::format("{:.4g} {} {:.4g} ({})", value.get<double>(), r.passed ? ">=" : "<", bound, counts);
  return r;
}

/// ours < theirs (strictly), null on either side fails.
CheckResult lowerThan(const std::string& name, const nlohmann::json& ours, const nlohmann::json& theirs,
                      const std::string& what, const std::string& base) {
  CheckResult r{name, ours, theirs, false, ""};
  if (!theirs.is_number()) r.detail = "baseline '" + base + "' has no " + what + " (not run, or not measurable)";
  else if (!ours.is_number()) r.detail = "no " + what + " for the estimator";
  else {
    r.passed = ours.get<double>() < theirs.get<double>();
    r.detail = fmt::format("{} {:.4g} {} {} {:.4g}", what, ours.get<double>(), r.passed ? "<" : ">=", base,
                           theirs.get<double>());
  }
  return r;
}

nlohmann::json at(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return nullptr;
    p = &(*p)[k];
  }
  return *p;
}

/// Outage event timing (metrics.gnss.outage, gnss_outage.cpp); `none` non-empty: no GNSS metrics.
void outageChecks(const GnssCheck& c, const nlohmann::json& o, const std::string& none,
                  std::vector<CheckResult>& out) {
  const nlohmann::json counts = at(o, {"counts"});
  const std::string why = !none.empty()        ? none
                          : o.contains("error") ? o["error"].get<std::string>()
                                                : "outages graded " + at(counts, {"graded"}).dump() + ", missed " +
                                                      at(counts, {"missed"}).dump() + ", not recovered " +
                                                      at(counts, {"not_recovered"}).dump();
  const nlohmann::json tol = at(o, {"early_tolerance_s"});
  const double early = tol.is_number() ? tol.get<double>() : 0.0;
  // An event before its truth epoch (beyond one frame) is an early guess, not a fast detection.
  const auto notEarly = [&](const char* name, const char* key) {
    const nlohmann::json v = at(o, {key});
    CheckResult r{name, v, -early, v.is_number() && v.get<double>() >= -early, ""};
    r.detail = v.is_number() ? fmt::format("earliest delay {:.3f} s {} -{:.3f} s (one frame)", v.get<double>(),
                                           r.passed ? ">=" : "<", early)
                             : "not measured";
    r.detail += " (" + why + ")";
    out.push_back(r);
  };
  if (c.degraded_within_s >= 0) {
    out.push_back(upperBound("gnss.degraded_within_s", at(o, {"entry_delay_max_s"}), c.degraded_within_s, "s"));
    out.back().detail += " (" + why + ")";
    notEarly("gnss.degraded_not_early", "entry_delay_min_s");
    const nlohmann::json f = at(counts, {"degraded_outside_outages"});
    CheckResult r{"gnss.degraded_false_events", f, c.degraded_false_max,
                  f.is_number() && f.get<int>() <= c.degraded_false_max, ""};
    r.detail = f.is_number() ? fmt::format("{} gnss_degraded events outside every truth outage {} {}", f.get<int>(),
                                           r.passed ? "<=" : ">", c.degraded_false_max)
                             : "not measured (" + why + ")";
    out.push_back(r);
  }
  if (c.recovered_within_s < 0) return;
  // An outage that lasts to the run's end has no exit to time: exit_delay_max_s is null and the
  // check says "not measured" (fails), so a scenario that checks recovery must leave the outage.
  out.push_back(upperBound("gnss.recovered_within_s", at(o, {"exit_delay_max_s"}), c.recovered_within_s, "s"));
  out.back().detail += " (" + why + ")";
  notEarly("gnss.recovered_not_early", "exit_delay_min_s");
}

void gnssChecks(const GnssCheck& c, const nlohmann::json& metrics, const nlohmann::json& baselines,
                std::vector<CheckResult>& out) {
  const nlohmann::json g = field(metrics, "gnss");
  const nlohmann::json ls = at(g, {"lowspeed"}), nl = at(g, {"nlos"});
  const auto n = [](const nlohmann::json& j, const char* k) { return at(j, {k}).dump(); };
  const std::string none = "no metrics.gnss: GNSS off in the simulator";
  const std::string slow = g.is_null() ? none
                                       : n(ls, "slow_gated") + " of " + n(ls, "slow_epochs") + " epochs with truth speed < " +
                                             fmt::format("{:g}", c.lowspeed_mps) + " m/s (fusion running) gated";
  const std::string nlos = g.is_null() ? none
                           : nl.contains("error") ? nl["error"].get<std::string>()
                                                  : n(nl, "rejected") + " of " + n(nl, "sat_epochs") +
                                                        " NLOS satellite-epochs (update ran) rejected";
  if (c.lowspeed_gated_min >= 0)
    out.push_back(lowerBound("gnss.lowspeed_gated_share", at(g, {"lowspeed_gated_share"}), c.lowspeed_gated_min, slow));
  if (c.fast_gated_max >= 0) {
    out.push_back(upperBound("gnss.fast_gated_share", at(g, {"fast_gated_share"}), c.fast_gated_max, ""));
    out.back().detail += "(" + n(ls, "fast_gated") + " of " + n(ls, "fast_epochs") + " faster epochs gated)";
  }
  if (c.nlos_rejected_min >= 0)
    out.push_back(lowerBound("gnss.nlos_rejected_share", at(g, {"nlos_rejected_share"}), c.nlos_rejected_min, nlos));
  if (c.los_rejected_max >= 0) {
    out.push_back(upperBound("gnss.los_rejected_share", at(g, {"los_rejected_share"}), c.los_rejected_max, ""));
    out.back().detail += "(" + n(nl, "los_rejected") + " of " + n(nl, "los_sat_epochs") +
                         " line-of-sight satellite-epochs rejected)";
  }
  outageChecks(c, at(g, {"outage"}), g.is_null() ? none : "", out);
  for (const auto& b : c.enu_must_beat) {  // an estimator variant's ENU trajectory is "<name>_enu"
    const std::string key = baselines.contains(b + "_enu") ? b + "_enu" : b;
    out.push_back(lowerThan("gnss.enu_beats." + b, field(metrics, "enu_rmse_m"),
                            at(baselines, {key.c_str(), "enu", "ate_rmse_m"}), "ENU RMSE [m]", b));
  }
  for (const auto& b : c.growth_must_beat)
    out.push_back(lowerThan("gnss.growth_beats." + b, at(g, {"growth", "estimator", "growth_m"}),
                            at(g, {"growth", "baselines", b.c_str(), "growth_m"}),
                            "horizontal ENU error growth over the window [m]", b));
  for (const auto& b : c.drift_must_beat)
    out.push_back(lowerThan("gnss.drift_beats." + b, at(g, {"enu_drift", "h_drift_pct"}),
                            at(g, {"enu_drift", "baselines", b.c_str(), "h_drift_pct"}),
                            "horizontal ENU drift [% of distance]", b));
}

}  // namespace

std::vector<CheckResult> evaluateChecks(const Checks& checks, const nlohmann::json& metrics,
                                        const nlohmann::json& baselines) {
  std::vector<CheckResult> out;
  const auto& a = checks.accuracy;
  if (a.ate_rmse_max >= 0)
    out.push_back(upperBound("accuracy.ate_rmse_m", field(metrics, "ate_rmse_m"), a.ate_rmse_max, "m"));
  if (a.drift_pct_max >= 0)
    out.push_back(upperBound("accuracy.drift_pct", field(metrics, "drift_pct"), a.drift_pct_max, "%"));
  if (a.ate_pct_max >= 0)
    out.push_back(upperBound("accuracy.ate_pct", field(metrics, "ate_pct"), a.ate_pct_max, "%"));
  if (a.rpe_1m_max >= 0)
    out.push_back(upperBound("accuracy.rpe_1m_m", field(metrics, "rpe_1m_m"), a.rpe_1m_max, "m"));
  if (a.enu_rmse_max >= 0)
    out.push_back(upperBound("accuracy.enu_rmse_m", field(metrics, "enu_rmse_m"), a.enu_rmse_max, "m"));
  if (field(metrics, "alignment_ill_posed") == true)  // said beside every aligned figure
    for (auto& r : out)
      if (r.name.rfind("accuracy.", 0) == 0 && r.name != "accuracy.enu_rmse_m")
        r.detail += fmt::format(" (ill-posed {} alignment: a {:.1f} deg rotation of the fit costs no more than the "
                                "residual, so the fit may have absorbed error)",
                                field(metrics, "align").get<std::string>(),
                                field(metrics, "alignment_rotation_leverage_deg").get<double>());
  if (!checks.init.mode.empty()) {
    const auto mode = field(metrics, "init_mode");
    CheckResult r{"init.mode", mode, checks.init.mode, false, ""};
    r.passed = mode.is_string() && mode.get<std::string>() == checks.init.mode;
    r.detail = "initialized as " + (mode.is_string() ? mode.get<std::string>() : std::string("never")) +
               ", expected " + checks.init.mode;
    out.push_back(r);
  }
  if (checks.init.time_max_s >= 0)
    out.push_back(upperBound("init.time_s", field(metrics, "init_time_s"), checks.init.time_max_s, "s"));
  if (checks.visual_rejoin.enabled()) {
    CheckResult r = upperBound("visual_rejoin.delay_s", at(metrics, {"visual_rejoin", "delay_s"}),
                               checks.visual_rejoin.within_s, "s");
    const nlohmann::json reason = at(metrics, {"visual_rejoin", "reason"});
    if (reason.is_string()) r.detail += ": " + reason.get<std::string>();
    else r.detail += " after the " + checks.visual_rejoin.after + " fault";
    out.push_back(r);
  }
  for (const auto& d : checks.detections) {
    const nlohmann::json det = metrics.contains("detections") && metrics["detections"].contains(d.key())
                                   ? metrics["detections"][d.key()] : nlohmann::json::object();
    const std::string base = "detect." + d.key();
    auto lower = [&](const char* what, double bound) {
      const auto v = field(det, what);
      CheckResult r{base + "." + what, v, bound, v.is_number() && v.get<double>() >= bound, ""};
      r.detail = v.is_number() ? fmt::format("{:.3f} {} {:.3f}", v.get<double>(), r.passed ? ">=" : "<", bound)
                               : std::string("not measured");
      out.push_back(r);
    };
    if (d.recall_min >= 0) lower("recall", d.recall_min);
    if (d.precision_min >= 0) lower("precision", d.precision_min);
    if (d.latency_max_s >= 0) out.push_back(upperBound(base + ".latency_s", field(det, "latency_s"), d.latency_max_s, "s"));
    if (d.false_alarm_max >= 0)
      out.push_back(upperBound(base + ".false_alarm_rate", field(det, "false_alarm_rate"), d.false_alarm_max, ""));
    if (d.event_recall_min >= 0) {
      lower("event_recall", d.event_recall_min);
      out.back().detail += " (" + field(det, "events_detected").dump() + " of " + field(det, "events").dump() +
                           " events with >= half their frames flagged)";
    }
    if (d.false_events_per_min_max >= 0) {
      out.push_back(upperBound(base + ".false_events_per_min", field(det, "false_events_per_min"),
                               d.false_events_per_min_max, "/min"));
      out.back().detail += " (" + field(det, "false_events").dump() + " flagged spans outside the truth)";
    }
  }
  for (const auto& name : checks.baselines.must_beat) {
    const auto ours = field(metrics, "ate_rmse_m");
    CheckResult r{"beats." + name, ours, nullptr, false, ""};
    if (!baselines.contains(name) || !baselines[name].contains("ate_rmse_m") ||
        !baselines[name]["ate_rmse_m"].is_number()) {
      r.detail = "baseline '" + name + "' has no ATE (not run or failed)";
    } else if (!ours.is_number()) {
      r.detail = "no ATE for the estimator";
    } else {
      const double b = baselines[name]["ate_rmse_m"].get<double>() * (1.0 + checks.baselines.tolerance);
      r.bound = b;
      r.passed = ours.get<double>() <= b;
      r.detail = fmt::format("ATE {:.4g} m vs {} {:.4g} m (bound x{:.2f} of it)", ours.get<double>(),
                             name, baselines[name]["ate_rmse_m"].get<double>(), 1.0 + checks.baselines.tolerance);
    }
    out.push_back(r);
  }
  gnssChecks(checks.gnss, metrics, baselines, out);
  dynamicFeatureChecks(checks.dynamic_features, metrics, out);
  for (const auto& b : checks.regression) {  // after the checks they name, for this run's variant
    if ((b.variant == "quick") != checks.quick_run) continue;
    const auto it = std::find_if(out.begin(), out.end(), [&](const CheckResult& c) { return c.name == b.check; });
    if (it == out.end()) {
      out.push_back({b.check + ".regression", nullptr, b.max, false, "no check named '" + b.check + "' in this scenario"});
      continue;
    }
    const nlohmann::json v = it->value;
    out.push_back(upperBound(b.check + ".regression", v, b.max, ""));
    out.back().detail += "(regression bound: " + b.source + ")";
  }
  // Always: an estimator that outputs nothing for a span cannot pass on the rest.
  const nlohmann::json cov = at(metrics, {"coverage"});
  out.push_back(lowerBound("coverage", at(cov, {"share"}), checks.coverage_min,
                           at(cov, {"frames_with_pose"}).dump() + " of " + at(cov, {"frames"}).dump() +
                               " camera frames from " + at(cov, {"from_s"}).dump() + " s with an estimated pose"));
  return out;
}

}  // namespace gf
