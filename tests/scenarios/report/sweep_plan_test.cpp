#include "scenarios/report/sweep_plan.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "estimator/io/strict_yaml.hpp"

namespace gf {
namespace {
namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("gf_sweep_plan_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// A finished run folder: results.json as `groundfusion run` writes it last.
void finishRun(const fs::path& shard, const std::string& run, int seed, bool passed) {
  fs::create_directories(shard / run);
  std::ofstream(shard / run / "results.json")
      << nlohmann::json{{"seed", seed}, {"passed", passed}, {"checks", nlohmann::json::array()},
                        {"metrics", {{"ate_rmse_m", 0.01 * seed}}}}.dump();
}

TEST(SweepPlan, RunListIsCombinationThenSeed) {
  const SweepPlan p = makeSweepPlan("s.yaml", true, {"a=1,2"}, 7, 3, 1, 4);
  ASSERT_EQ(p.runs.size(), 6u);
  EXPECT_EQ(p.runs[0].name, "c0_s7");
  EXPECT_EQ(p.runs[5].name, "c1_s9");
  EXPECT_EQ(p.runs[5].params[0].second, "2");
  EXPECT_EQ(p.mine(), (std::vector<std::size_t>{1, 5}));
}

TEST(SweepPlan, RoundTripAndStudyIdentity) {
  const fs::path d = freshDir("roundtrip");
  EXPECT_FALSE(readSweepPlan(d.string()));
  const SweepPlan p = makeSweepPlan("s.yaml", false, {"a=1,2", "b=x"}, 3, 2, 0, 2);
  writeSweepPlan(d.string(), p);
  const auto q = readSweepPlan(d.string());
  ASSERT_TRUE(q);
  EXPECT_EQ(q->toJson(), p.toJson());
  SweepPlan other = p;
  other.shard = 1;
  EXPECT_TRUE(p.sameStudy(other));  // another slice of the same study
  EXPECT_FALSE(p.sameStudy(makeSweepPlan("s.yaml", false, {"a=1,2", "b=x"}, 4, 2, 0, 2)));  // other seeds
  std::ofstream(d / "sweep_plan.json") << R"({"scenario": "s.yaml", "quick": 1})";
  try {
    readSweepPlan(d.string());
    FAIL() << "a malformed plan must be an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep_plan.json: field 'quick'"), std::string::npos) << e.what();
  }
}

TEST(SweepPlan, MergeNamesTheRunsAKilledOrAbsentShardDidNotFinish) {
  const fs::path d = freshDir("merge");
  // 3 seeds x 2 combinations in 3 shards: shard 0 finished, shard 1 was killed after its first
  // run (the second left a folder without results.json), shard 2 never started.
  for (int i = 0; i < 2; ++i) {
    const fs::path shard = d / ("shard" + std::to_string(i));
    fs::create_directories(shard);
    writeSweepPlan(shard.string(), makeSweepPlan("s.yaml", true, {"a=1,2"}, 1, 3, i, 3));
  }
  const SweepPlan p = makeSweepPlan("s.yaml", true, {"a=1,2"}, 1, 3, 0, 3);
  for (std::size_t i : p.mine()) finishRun(d / "shard0", p.runs[i].name, p.runs[i].seed, true);
  finishRun(d / "shard1", "c0_s2", 2, false);
  fs::create_directories(d / "shard1" / "c1_s2");
  const MergedSweep m = mergeSweepFolders({(d / "shard0").string(), (d / "shard1").string(), (d / "shard2").string()});
  ASSERT_EQ(m.runs.size(), 3u);
  EXPECT_EQ(m.runs[0].seed, 1);
  EXPECT_EQ(m.runs[1].exit_code, 1);  // the failed run counts, it finished
  std::vector<std::string> missing;
  for (const auto& r : m.missing) missing.push_back(r.name);
  EXPECT_EQ(missing, (std::vector<std::string>{"c0_s3", "c1_s2", "c1_s3"}));
  // A folder of another study cannot be merged in.
  fs::create_directories(d / "shard2");
  writeSweepPlan((d / "shard2").string(), makeSweepPlan("s.yaml", true, {"a=1,3"}, 1, 3, 2, 3));
  EXPECT_THROW(mergeSweepFolders({(d / "shard0").string(), (d / "shard2").string()}), InputError);
  // Nor the same slice twice.
  EXPECT_THROW(mergeSweepFolders({(d / "shard0").string(), (d / "shard0").string()}), InputError);
}

}  // namespace
}  // namespace gf
