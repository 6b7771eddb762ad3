// The human-readable run report (report.md) and its plots (plots/*.png).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/core/scenario.hpp"
#include "scenarios/eval/trajectory_eval.hpp"
#include "scenarios/run/run_outputs.hpp"

namespace gf {

/// A results.json check's status: "passed", "failed" or "not_measured" (files written before
/// the status existed: from "passed").
std::string checkStatus(const nlohmann::json& check);

/// plots/trajectory_xy.png (gt, estimate, baselines, top-down) and plots/ate_over_time.png.
void writePlots(const std::string& run_dir, const RunRecord& rec, const eval::EvalResult& est,
                const std::vector<std::pair<std::string, eval::EvalResult>>& baselines);

/// report.md: scenario, verdict, checks table, metrics, baselines, timing, plots.
void writeReport(const std::string& path, const Scenario& s, const nlohmann::json& results,
                 bool with_plots);

}  // namespace gf
