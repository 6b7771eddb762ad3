#include "scenarios/run/checks.hpp"

#include <fmt/format.h>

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
      r.detail = fmt::format("ATE {:.4g} m vs {} {:.4g} m (x{:.2f} tolerance)", ours.get<double>(),
                             name, baselines[name]["ate_rmse_m"].get<double>(), 1.0 + checks.baselines.tolerance);
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace gf
