// `sweep --slurm`: the sbatch scripts of a sweep (an array job, one task per shard, and a merge
// job that runs after it) and their submission with sbatch.
#pragma once

#include <string>
#include <vector>

namespace gf {

struct SlurmOptions {
  int array_size = 0;         // shards = array tasks; 0: one per run, at most 64
  std::string partition;      // empty: the cluster's default
  std::string time = "01:00:00";
  int cpus_per_task = 1;      // also the shard's --jobs
};

struct SlurmJob {
  std::string program;             // absolute path of groundfusion
  std::string workdir;             // absolute: where relative paths in the sweep resolve
  std::string out;                 // absolute output folder: shard<i>/, all/, slurm/ inside
  std::string name;                // job name stem
  std::vector<std::string> sweep;  // sweep arguments without --shard, --out and --jobs
  std::string data_dir;            // GF_DATA_DIR to export (empty: none)
  int runs = 0;                    // size of the run list, for the script's comment
  std::string describe;            // one line: what the run list is
};

/// Quotes one word for bash ('...' with embedded quotes escaped).
std::string shellQuote(const std::string& word);
/// "HH:MM:SS", "MM:SS", "D-HH:MM:SS" or minutes; throws InputError otherwise.
void validateSlurmTime(const std::string& t);

std::string arrayScript(const SlurmJob& job, const SlurmOptions& o);
std::string mergeScript(const SlurmJob& job, const SlurmOptions& o);

/// Runs `sbatch --parsable [extra...] script` and returns the job id; throws InputError with
/// sbatch's own message when it fails.
std::string submitSbatch(const std::string& script, const std::vector<std::string>& extra);

}  // namespace gf
