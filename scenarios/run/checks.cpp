#include "scenarios/run/checks.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "scenarios/run/dynamic_eval.hpp"

namespace gf {
namespace {

/// The checks out[first..] are not measured when the run lacks what they need (`missing`).
void notMeasuredFrom(std::vector<CheckResult>& out, std::size_t first, const std::string& missing) {
  if (missing.empty()) return;
  for (std::size_t k = first; k < out.size(); ++k) {
    const std::string better = out[k].better;
    out[k] = notMeasured(out[k].name, out[k].bound, missing);
    out[k].better = better;
  }
}

/// value <= bound, where an unmeasured value fails.
CheckResult upperBound(const std::string& name, const Measured& value, double bound, const std::string& unit) {
  CheckResult r{name, toJson(value), bound, false, ""};
  r.better = "lower";
  if (!value) {
    r.detail = "not measured (null)";
    return r;
  }
  r.passed = *value <= bound;
  r.detail = fmt::format("{:.4g} {} {} {:.4g} {}", *value, unit, r.passed ? "<=" : ">", bound, unit);
  return r;
}

/// value >= bound, where an unmeasured value fails; `counts` explains the share.
CheckResult lowerBound(const std::string& name, const Measured& value, double bound, const std::string& counts) {
  CheckResult r{name, toJson(value), bound, false, ""};
  r.better = "higher";
  if (!value) {
    r.detail = "not measurable (" + counts + ")";
    return r;
  }
  r.passed = *value >= bound;
  r.detail = fmt::format("{:.4g} {} {:.4g} ({})", *value, r.passed ? ">=" : "<", bound, counts);
  return r;
}

/// ours < theirs (strictly): a baseline without the figure is not measured, an estimator
/// without it fails.
CheckResult lowerThan(const std::string& name, const Measured& ours, const Measured& theirs, const std::string& what,
                      const std::string& base) {
  CheckResult r{name, toJson(ours), toJson(theirs), false, ""};
  r.better = "lower";
  if (!theirs) {
    r = notMeasured(name, nullptr, "baseline '" + base + "' has no " + what + " (not run, or not measurable)");
    r.better = "lower";
    return r;
  }
  if (!ours) r.detail = "no " + what + " for the estimator";
  else {
    r.passed = *ours < *theirs;
    r.detail = fmt::format("{} {:.4g} {} {} {:.4g}", what, *ours, r.passed ? "<" : ">=", base, *theirs);
  }
  return r;
}

/// A DetectionResult ratio: < 0 there means not measured.
Measured ratio(double v) { return v < 0 ? Measured() : Measured(v); }

Measured baselineValue(const std::map<std::string, Measured>& m, const std::string& name) {
  const auto it = m.find(name);
  return it == m.end() ? Measured() : it->second;
}

/// Outage event timing (metrics.gnss.outage, gnss_outage.cpp); o null: no GNSS metrics.
void outageChecks(const GnssCheck& c, const OutageFigures* o, const std::string& none, std::vector<CheckResult>& out) {
  const OutageFigures empty;
  const OutageFigures& f = o ? *o : empty;
  const std::string why = !o                  ? none
                          : !f.error.empty() ? f.error
                                             : fmt::format("outages graded {}, missed {}, not recovered {}", f.graded,
                                                           f.missed, f.not_recovered);
  const double early = f.early_tolerance_s;
  const std::size_t first = out.size();
  // An event before its truth epoch (beyond one frame) is an early guess, not a fast detection.
  const auto notEarly = [&](const char* name, const Measured& v) {
    CheckResult r{name, toJson(v), -early, v && *v >= -early, ""};
    r.better = "higher";
    r.detail = v ? fmt::format("earliest delay {:.3f} s {} -{:.3f} s (one frame)", *v, r.passed ? ">=" : "<", early)
                 : "not measured";
    r.detail += " (" + why + ")";
    out.push_back(r);
  };
  if (c.degraded_within_s >= 0) {
    out.push_back(upperBound("gnss.degraded_within_s", f.entry_delay_max_s, c.degraded_within_s, "s"));
    out.back().detail += " (" + why + ")";
    notEarly("gnss.degraded_not_early", f.entry_delay_min_s);
    const bool measured = o && f.error.empty();
    CheckResult r{"gnss.degraded_false_events", measured ? nlohmann::json(f.degraded_outside_outages) : nlohmann::json(),
                  c.degraded_false_max, measured && f.degraded_outside_outages <= c.degraded_false_max, ""};
    r.better = "lower";
    r.detail = measured ? fmt::format("{} gnss_degraded events outside every truth outage {} {}",
                                      f.degraded_outside_outages, r.passed ? "<=" : ">", c.degraded_false_max)
                        : "not measured (" + why + ")";
    out.push_back(r);
  }
  if (c.recovered_within_s >= 0) {
    // An outage that lasts to the run's end has no exit to time: exit_delay_max_s is empty and the
    // check says "not measured" (fails), so a scenario that checks recovery must leave the outage.
    out.push_back(upperBound("gnss.recovered_within_s", f.exit_delay_max_s, c.recovered_within_s, "s"));
    out.back().detail += " (" + why + ")";
    notEarly("gnss.recovered_not_early", f.exit_delay_min_s);
  }
  notMeasuredFrom(out, first, o ? f.error : "");  // no GNSS truth log: nothing to time against
}

void gnssChecks(const GnssCheck& c, const RunMetrics& metrics, const BaselineTable& baselines,
                std::vector<CheckResult>& out) {
  const GnssFigures* g = metrics.gnss ? &*metrics.gnss : nullptr;
  const std::string none = "no metrics.gnss: GNSS off in the simulator";
  const std::string no_truth = g ? g->missing : "";
  std::size_t first = out.size();
  if (c.lowspeed_gated_min >= 0) {
    const std::string slow = !g ? none
                                : fmt::format("{} of {} epochs with truth speed < {:g} m/s (fusion running) gated",
                                              g->lowspeed.slow_gated, g->lowspeed.slow_epochs, c.lowspeed_mps);
    out.push_back(lowerBound("gnss.lowspeed_gated_share", g ? g->lowspeed.lowspeed_gated_share : Measured(),
                             c.lowspeed_gated_min, slow));
  }
  if (c.fast_gated_max >= 0) {
    out.push_back(upperBound("gnss.fast_gated_share", g ? g->lowspeed.fast_gated_share : Measured(), c.fast_gated_max, ""));
    out.back().detail += g ? fmt::format("({} of {} faster epochs gated)", g->lowspeed.fast_gated, g->lowspeed.fast_epochs)
                           : "(" + none + ")";
  }
  notMeasuredFrom(out, first, no_truth);
  first = out.size();
  const auto nlosWhy = [&] {
    return !g                     ? none
           : !g->nlos.error.empty() ? g->nlos.error
                                    : fmt::format("{} of {} NLOS satellite-epochs (update ran) rejected",
                                                  g->nlos.rejected, g->nlos.sat_epochs);
  };
  if (c.nlos_rejected_min >= 0)
    out.push_back(lowerBound("gnss.nlos_rejected_share", g ? g->nlos.nlos_rejected_share : Measured(),
                             c.nlos_rejected_min, nlosWhy()));
  if (c.los_rejected_max >= 0) {
    out.push_back(upperBound("gnss.los_rejected_share", g ? g->nlos.los_rejected_share : Measured(), c.los_rejected_max, ""));
    out.back().detail += g && g->nlos.error.empty()
                             ? fmt::format("({} of {} line-of-sight satellite-epochs rejected)", g->nlos.los_rejected,
                                           g->nlos.los_sat_epochs)
                             : "(" + nlosWhy() + ")";
  }
  notMeasuredFrom(out, first, g ? g->nlos.error : "");
  outageChecks(c, g ? &g->outage : nullptr, none, out);
  first = out.size();
  for (const auto& b : c.enu_must_beat) {  // an estimator variant's ENU trajectory is "<name>_enu"
    const auto it = baselines.count(b + "_enu") ? baselines.find(b + "_enu") : baselines.find(b);
    const Measured theirs = it != baselines.end() && it->second.enu ? it->second.enu->ate_rmse_m : Measured();
    out.push_back(lowerThan("gnss.enu_beats." + b, metrics.enuRmse(), theirs, "ENU RMSE [m]", b));
  }
  notMeasuredFrom(out, first, metrics.enu ? metrics.enu->missing : "");
  first = out.size();
  for (const auto& b : c.growth_must_beat) {
    const bool has = g && g->growth;
    out.push_back(lowerThan("gnss.growth_beats." + b, has ? g->growth->estimator : Measured(),
                            has ? baselineValue(g->growth->baselines, b) : Measured(),
                            "horizontal ENU error growth over the window [m]", b));
  }
  for (const auto& b : c.drift_must_beat)
    out.push_back(lowerThan("gnss.drift_beats." + b, g ? g->enu_drift.estimator : Measured(),
                            g ? baselineValue(g->enu_drift.baselines, b) : Measured(),
                            "horizontal ENU drift [% of distance]", b));
  notMeasuredFrom(out, first, no_truth);
}

void detectionChecks(const DetectionSpec& d, const DetectionResult* det, std::vector<CheckResult>& out) {
  const std::size_t first = out.size();
  const DetectionResult none;
  const DetectionResult& r0 = det ? *det : none;
  const std::string base = "detect." + d.key();
  const auto lower = [&](const char* what, double v, double bound) {
    const Measured m = det ? ratio(v) : Measured();
    CheckResult r{base + "." + what, toJson(m), bound, m && *m >= bound, ""};
    r.better = "higher";
    r.detail = m ? fmt::format("{:.3f} {} {:.3f}", *m, r.passed ? ">=" : "<", bound) : std::string("not measured");
    out.push_back(r);
  };
  const auto measured = [&](double v) { return det ? ratio(v) : Measured(); };
  if (d.recall_min >= 0) lower("recall", r0.recall, d.recall_min);
  if (d.precision_min >= 0) lower("precision", r0.precision, d.precision_min);
  if (d.latency_max_s >= 0) out.push_back(upperBound(base + ".latency_s", measured(r0.latency_s), d.latency_max_s, "s"));
  if (d.false_alarm_max >= 0)
    out.push_back(upperBound(base + ".false_alarm_rate", measured(r0.false_alarm_rate), d.false_alarm_max, ""));
  if (d.event_recall_min >= 0) {
    lower("event_recall", r0.event_recall, d.event_recall_min);
    out.back().detail += det ? fmt::format(" ({} of {} events with >= half their frames flagged)", r0.events_detected,
                                           r0.events)
                             : " (not graded)";
  }
  if (d.false_events_per_min_max >= 0) {
    out.push_back(
        upperBound(base + ".false_events_per_min", measured(r0.false_events_per_min), d.false_events_per_min_max, "/min"));
    out.back().detail += det ? fmt::format(" ({} flagged spans outside the truth)", r0.false_events) : " (not graded)";
  }
  notMeasuredFrom(out, first, r0.missing);
}

}  // namespace

CheckResult notMeasured(const std::string& name, const nlohmann::json& bound, const std::string& why) {
  CheckResult r{name, nullptr, bound, false, "not measured: " + why};
  r.measured = false;
  return r;
}

std::vector<CheckResult> evaluateChecks(const Checks& checks, const RunMetrics& metrics, const BaselineTable& baselines) {
  std::vector<CheckResult> out;
  const auto& a = checks.accuracy;
  const AccuracyFigures& acc = metrics.accuracy;
  if (a.ate_rmse_max >= 0) out.push_back(upperBound("accuracy.ate_rmse_m", acc.ate_rmse_m, a.ate_rmse_max, "m"));
  if (a.drift_pct_max >= 0) out.push_back(upperBound("accuracy.drift_pct", acc.drift_pct, a.drift_pct_max, "%"));
  if (a.drift_z_pct_max >= 0) out.push_back(upperBound("accuracy.drift_z_pct", acc.drift_z_pct, a.drift_z_pct_max, "%"));
  if (a.ate_pct_max >= 0) out.push_back(upperBound("accuracy.ate_pct", acc.ate_pct, a.ate_pct_max, "%"));
  if (a.rpe_1m_max >= 0) out.push_back(upperBound("accuracy.rpe_1m_m", acc.rpe("rpe_1m_m"), a.rpe_1m_max, "m"));
  notMeasuredFrom(out, 0, acc.missing);
  if (a.enu_rmse_max >= 0) {
    out.push_back(upperBound("accuracy.enu_rmse_m", metrics.enuRmse(), a.enu_rmse_max, "m"));
    notMeasuredFrom(out, out.size() - 1, metrics.enu ? metrics.enu->missing : "");
  }
  if (acc.ill_posed)  // said beside every aligned figure
    for (auto& r : out)
      if (r.name.rfind("accuracy.", 0) == 0 && r.name != "accuracy.enu_rmse_m")
        r.detail += fmt::format(" (ill-posed {} alignment: a {:.1f} deg rotation of the fit costs no more than the "
                                "residual, so the fit may have absorbed error)",
                                acc.align, acc.rotation_leverage_deg);
  const InitFigures& init = metrics.init;
  if (!checks.init.mode.empty()) {
    CheckResult r{"init.mode", init.mode ? nlohmann::json(*init.mode) : nlohmann::json(), checks.init.mode, false, ""};
    r.passed = init.mode && *init.mode == checks.init.mode;
    r.detail = "initialized as " + init.mode.value_or("never") + ", expected " + checks.init.mode;
    out.push_back(r);
  }
  if (checks.init.time_max_s >= 0) out.push_back(upperBound("init.time_s", init.time_s, checks.init.time_max_s, "s"));
  if (checks.visual_rejoin.enabled()) {
    const VisualRejoinFigures none{{}, {}, {}, "not evaluated", ""};
    const VisualRejoinFigures& v = metrics.visual_rejoin ? *metrics.visual_rejoin : none;
    CheckResult r = upperBound("visual_rejoin.delay_s", v.delay_s, checks.visual_rejoin.within_s, "s");
    if (!v.reason.empty()) r.detail += ": " + v.reason;
    else r.detail += " after the " + checks.visual_rejoin.after + " fault";
    out.push_back(r);
    notMeasuredFrom(out, out.size() - 1, v.missing);
  }
  for (const auto& d : checks.detections) {
    const auto it = metrics.detections.find(d.key());
    detectionChecks(d, it == metrics.detections.end() ? nullptr : &it->second, out);
  }
  const std::size_t beats = out.size();
  for (const auto& name : checks.baselines.must_beat) {
    const Measured& ours = acc.ate_rmse_m;
    CheckResult r{"beats." + name, toJson(ours), nullptr, false, ""};
    r.better = "lower";
    const auto it = baselines.find(name);
    const Measured theirs = it == baselines.end() ? Measured() : it->second.local.ate_rmse_m;
    if (!theirs) {
      r = notMeasured(r.name, nullptr,
                      it == baselines.end() ? "baseline '" + name + "' did not run"
                                            : "baseline '" + name + "' has no ATE (" + it->second.local.eval_error + ")");
      r.better = "lower";
    } else if (!ours) {
      r.detail = "no ATE for the estimator";
    } else {
      const double b = *theirs * (1.0 + checks.baselines.tolerance);
      r.bound = b;
      r.passed = *ours <= b;
      r.detail = fmt::format("ATE {:.4g} m vs {} {:.4g} m (bound x{:.2f} of it)", *ours, name, *theirs,
                             1.0 + checks.baselines.tolerance);
    }
    out.push_back(r);
  }
  notMeasuredFrom(out, beats, acc.missing);  // no ground truth: nothing to compare on either side
  gnssChecks(checks.gnss, metrics, baselines, out);
  dynamicFeatureChecks(checks.dynamic_features, metrics.dynamic, out);
  for (const auto& b : checks.regression) {  // after the checks they name, for this run's variant
    if ((b.variant == "quick") != checks.quick_run) continue;
    const auto it = std::find_if(out.begin(), out.end(), [&](const CheckResult& c) { return c.name == b.check; });
    if (it == out.end()) {
      out.push_back({b.check + ".regression", nullptr, b.max, false, "no check named '" + b.check + "' in this scenario",
                     true, "lower"});
      continue;
    }
    const Measured v = it->value.is_number() ? Measured(it->value.get<double>()) : Measured();
    if (!it->measured) {
      out.push_back(notMeasured(b.check + ".regression", b.max, "'" + b.check + "' is not measured"));
      out.back().better = "lower";
      continue;
    }
    out.push_back(upperBound(b.check + ".regression", v, b.max, ""));
    out.back().detail += "(regression bound: " + b.source + ")";
  }
  // Always: an estimator that outputs nothing for a span cannot pass on the rest.
  const CoverageFigures& cov = metrics.coverage;
  out.push_back(lowerBound("coverage", cov.share, checks.coverage_min,
                           fmt::format("{} of {} camera frames from {:g} s with an estimated pose", cov.frames_with_pose,
                                       cov.frames, cov.from_s)));
  return out;
}

}  // namespace gf
