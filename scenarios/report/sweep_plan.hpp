// The run list of a sweep, fixed before anything runs and written beside each shard's output
// (sweep_plan.json): which scenario, overrides and seeds make run "c<combination>_s<seed>".
// A shard resumes against it (skips the runs whose results.json is complete), and `sweep merge`
// reads it to name the runs that are missing instead of summarising fewer runs silently.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/report/sweep_summary.hpp"

namespace gf {

struct PlannedRun {
  std::string name;  // run folder name inside the shard's folder: "c<combo>_s<seed>"
  SweepCombo params;
  std::size_t combo_index = 0;
  int seed = 0;
};

struct SweepPlan {
  std::string scenario;            // scenario file as given
  bool quick = false;
  std::vector<std::string> specs;  // the --set specs, in order
  int first_seed = 0;
  int seeds = 1;
  int shard = 0, shards = 1;       // this folder's slice i of N
  std::vector<PlannedRun> runs;    // the full run list, every shard's, in grid order

  /// The run-list indices of this folder's slice.
  std::vector<std::size_t> mine() const { return shardIndices(runs.size(), shard, shards); }
  nlohmann::json toJson() const;
  /// True when both describe the same study (everything but the slice).
  bool sameStudy(const SweepPlan& o) const;
};

/// The full run list of the grid, combination then seed.
SweepPlan makeSweepPlan(const std::string& scenario, bool quick, const std::vector<std::string>& specs,
                        int first_seed, int seeds, int shard, int shards);

/// Reads dir/sweep_plan.json; nullopt when the folder has none (a sweep written before plans
/// were kept). Throws InputError naming the file and field when it is malformed.
std::optional<SweepPlan> readSweepPlan(const std::string& dir);
void writeSweepPlan(const std::string& dir, const SweepPlan& plan);

/// A merged study: the runs found, in grid order, and the planned runs that were not.
struct MergedSweep {
  std::vector<SweepRun> runs;
  std::vector<PlannedRun> missing;
};

/// Merges shard folders. A folder with a plan contributes its slice's run folders that hold a
/// complete results.json (so a shard killed midway still gives its finished runs); one without
/// gives its sweep.json. Missing: planned runs of any slice that no folder gave. Throws
/// InputError when the folders' plans describe different studies or a run appears twice.
MergedSweep mergeSweepFolders(const std::vector<std::string>& dirs);

}  // namespace gf
