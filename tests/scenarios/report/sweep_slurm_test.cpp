#include "scenarios/report/sweep_slurm.hpp"

#include <gtest/gtest.h>

#include "estimator/io/strict_yaml.hpp"

namespace gf {
namespace {

SlurmJob job() {
  SlurmJob j;
  j.program = "/opt/gf/bin/groundfusion";
  j.workdir = "/work";
  j.out = "/shared/sweeps/pull";
  j.name = "gf-sweep-anomaly";
  j.sweep = {"sweep", "/work/scenarios/anomaly.yaml", "--quick", "--set", "faults[0].speed=0.1,0.2", "--seeds", "5",
             "--first-seed", "11"};
  j.data_dir = "/work";
  j.runs = 10;
  j.describe = "2 combinations x 5 seeds from 11";
  return j;
}

TEST(SweepSlurm, ArrayScriptFixesTheRunListAndOneShardPerTask) {
  SlurmOptions o;
  o.array_size = 4;
  o.cpus_per_task = 2;
  o.partition = "short";
  const std::string s = arrayScript(job(), o);
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u);
  for (const char* want : {"#SBATCH --array=0-3\n", "#SBATCH --cpus-per-task=2\n", "#SBATCH --partition=short\n",
                           "#SBATCH --output=/shared/sweeps/pull/slurm/shard_%a.log\n", "export GF_DATA_DIR=/work\n",
                           "'faults[0].speed=0.1,0.2' --seeds 5 --first-seed 11",
                           "--shard \"${SLURM_ARRAY_TASK_ID}/4\"", "--out /shared/sweeps/pull/shard\"${SLURM_ARRAY_TASK_ID}\"",
                           "sbatch --array=K sweep.sbatch"})
    EXPECT_NE(s.find(want), std::string::npos) << want << "\n" << s;
  // Every #SBATCH line comes before the first command, or sbatch ignores it.
  EXPECT_LT(s.rfind("#SBATCH"), s.find("set -euo pipefail"));
}

TEST(SweepSlurm, MergeScriptListsEveryShard) {
  SlurmOptions o;
  o.array_size = 4;
  const std::string s = mergeScript(job(), o);
  EXPECT_NE(s.find("sweep merge /shared/sweeps/pull/shard{0..3}"), std::string::npos) << s;
  EXPECT_NE(s.find("--out /shared/sweeps/pull/all"), std::string::npos) << s;
  EXPECT_EQ(s.find("--partition"), std::string::npos);  // the cluster's default
}

TEST(SweepSlurm, QuotingTimesAndUnsafePaths) {
  EXPECT_EQ(shellQuote("plain/path-1.yaml"), "plain/path-1.yaml");
  EXPECT_EQ(shellQuote("a b"), "'a b'");
  EXPECT_EQ(shellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(shellQuote(""), "''");
  for (const char* ok : {"01:00:00", "30:00", "2-12:00:00", "90"}) EXPECT_NO_THROW(validateSlurmTime(ok)) << ok;
  for (const char* bad : {"1h", "01:00:00:00", "", "-1"}) EXPECT_THROW(validateSlurmTime(bad), InputError) << bad;
  SlurmJob j = job();
  j.out = "/shared/my sweeps";
  SlurmOptions o;
  o.array_size = 2;
  EXPECT_THROW(arrayScript(j, o), InputError);  // #SBATCH lines cannot quote
}

}  // namespace
}  // namespace gf
