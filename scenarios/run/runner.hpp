// One scenario run: measurements (live sim or dataset) -> estimator + baselines -> files,
// evaluation and checks.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "scenarios/core/scenario.hpp"
#include "scenarios/run/source.hpp"

namespace gf {

struct RunOptions {
  std::string out_dir;          // run folder (created)
  std::string record_dir;       // when set, also write the dataset here (record)
  bool progress = false;        // progress bar on stderr
  bool baselines = true;        // run the scenario's baselines too
  bool plots = true;            // write plots/*.png
  bool map = false;             // build the dense colour map even when the scenario's map is off
  bool require_all = false;     // a check that is not measured fails the run (CI)
};

struct RunOutput {
  nlohmann::json results;       // the results.json object
  bool passed = false;
  bool invalid = false;         // the world did not do what the scenario declares (validity.hpp)
};

/// Runs `scenario` on `source`, writes trajectory.tum, groundtruth.tum, events.jsonl,
/// faults.jsonl, results.json, report.md, plots/ and the effective configuration into
/// opts.out_dir. Throws InputError on bad configuration.
RunOutput runScenario(const Scenario& scenario, MeasurementSource& source, const RunOptions& opts);

/// Only drives the source into a dataset folder (no estimator). A live simulator also writes
/// groundtruth_cam/imu.tum, wheel_truth.csv, labels.csv and faults.jsonl with params and truth;
/// segment: the moving-object masks too (segment/<t_ns>.png; throws InputError without a sim).
/// png_compression: zlib level of the images (sim::DatasetWriterOptions).
void recordDataset(const Scenario& scenario, MeasurementSource& source, const std::string& dir,
                   bool progress, bool segment = false, int png_compression = 0);

}  // namespace gf
