// Parameter sweeps / Monte-Carlo studies: the grid (value lists or numeric ranges), shards of
// the run list for batch schedulers, and the summary: one row per run (sweep.csv, sweep.json),
// per parameter combination the pass rate, ATE and detection-recall statistics over seeds
// (sweep.md) and, for a one-parameter sweep, curves with their spread (sweep_*.png).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace gf {

using SweepCombo = std::vector<std::pair<std::string, std::string>>;  // key=value pairs

struct SweepRun {
  SweepCombo params;       // key=value of this combination
  int seed = 0;
  int exit_code = 0;
  nlohmann::json results;  // results.json, null when missing
  std::size_t combo_index = 0;  // position of `params` in the full grid (orders merged shards)
};

/// Cartesian product of specs "key=v1,v2,..." or "key=start:step:stop" (numeric, inclusive,
/// at most 1000 values); throws InputError on a malformed spec.
std::vector<SweepCombo> expandGrid(const std::vector<std::string>& specs);

/// Parses "i/N" (0 <= i < N); throws InputError otherwise.
std::pair<int, int> parseShard(const std::string& spec);
/// Indices of the run list [0, n) that shard i of N runs: every N-th, starting at i.
std::vector<std::size_t> shardIndices(std::size_t n, int i, int count);

/// Writes sweep.csv, sweep.json, sweep.md and (one numeric parameter) the curves.
void writeSweepSummary(const std::string& out_dir, const std::vector<SweepRun>& runs);

/// Reads the runs back from a folder written by writeSweepSummary (for `sweep merge`);
/// throws InputError naming the file and entry when it is not such a folder.
std::vector<SweepRun> readSweepRuns(const std::string& dir);

/// Concatenates the runs of several shards in grid order (combination, then seed); throws
/// InputError when a run appears twice.
std::vector<SweepRun> mergeSweepRuns(const std::vector<std::vector<SweepRun>>& shards);

}  // namespace gf
