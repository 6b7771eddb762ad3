#include "scenarios/report/sweep_summary.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "estimator/io/strict_yaml.hpp"

namespace gf {
namespace {

TEST(SweepGrid, CartesianProduct) {
  const auto g = expandGrid({"a=1,2", "b.c=x,y,z"});
  ASSERT_EQ(g.size(), 6u);
  EXPECT_EQ(g[0][0].second, "1");
  EXPECT_EQ(g[0][1], (std::pair<std::string, std::string>{"b.c", "x"}));
  EXPECT_EQ(g[5][0].second, "2");
  EXPECT_EQ(g[5][1].second, "z");
  EXPECT_EQ(expandGrid({}).size(), 1u);  // no parameter: one default combination
}

TEST(SweepGrid, MalformedSpecsAreErrors) {
  EXPECT_THROW(expandGrid({"a"}), InputError);
  EXPECT_THROW(expandGrid({"=1"}), InputError);
  EXPECT_THROW(expandGrid({"a="}), InputError);
  EXPECT_THROW(expandGrid({"a=1,,2"}), InputError);
  EXPECT_THROW(expandGrid({"a=1,2,"}), InputError);
  EXPECT_THROW(expandGrid({"a=0:0:1"}), InputError);    // step must be > 0
  EXPECT_THROW(expandGrid({"a=1:0.1:0"}), InputError);  // stop before start
  EXPECT_THROW(expandGrid({"a=0:x:1"}), InputError);
  EXPECT_THROW(expandGrid({"a=0:1"}), InputError);
  EXPECT_THROW(expandGrid({"a=0:1e-6:10"}), InputError);  // too many values
}

TEST(SweepGrid, NumericRangesAreInclusiveAndPrintedShort) {
  const auto g = expandGrid({"faults[0].speed=0.1:0.1:0.5"});
  ASSERT_EQ(g.size(), 5u);
  EXPECT_EQ(g[0][0].first, "faults[0].speed");
  EXPECT_EQ(g[2][0].second, "0.3");  // not 0.30000000000000004
  EXPECT_EQ(g[4][0].second, "0.5");
  EXPECT_EQ(expandGrid({"a=2:1:2"}).size(), 1u);
}

TEST(SweepShard, SlicesCoverTheRunListOnce) {
  EXPECT_EQ(parseShard("1/3"), (std::pair<int, int>{1, 3}));
  for (const char* bad : {"3/3", "-1/2", "1", "a/2", "1/0", "1/2x"}) EXPECT_THROW(parseShard(bad), InputError) << bad;
  std::vector<int> hits(10, 0);
  for (int i = 0; i < 3; ++i)
    for (std::size_t k : shardIndices(10, i, 3)) ++hits.at(k);
  for (int h : hits) EXPECT_EQ(h, 1);
  EXPECT_EQ(shardIndices(10, 1, 3), (std::vector<std::size_t>{1, 4, 7}));
}

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(SweepShard, MergedShardsGiveTheSameSummaryAsOneSweep) {
  namespace fs = std::filesystem;
  const auto base = fs::temp_directory_path() / "gf_sweep_merge_test";
  fs::remove_all(base);
  auto res = [](double ate, double recall) {
    return nlohmann::json{{"passed", ate < 0.2},
                          {"metrics", {{"ate_rmse_m", ate}, {"detections", {{"slip->wheel_anomaly", {{"recall", recall}}}}}}}};
  };
  std::vector<SweepRun> all;
  const auto grid = expandGrid({"m=0.1:0.1:0.3"});
  for (std::size_t c = 0; c < grid.size(); ++c)
    for (int s = 1; s <= 2; ++s) all.push_back({grid[c], s, 0, res(0.1 * double(c + 1) + 0.01 * s, 0.5 + 0.1 * s), c});
  std::vector<std::vector<SweepRun>> shards(2);
  for (int i = 0; i < 2; ++i) {
    for (std::size_t k : shardIndices(all.size(), i, 2)) shards[std::size_t(i)].push_back(all[k]);
    fs::create_directories(base / std::to_string(i));
    writeSweepSummary((base / std::to_string(i)).string(), shards[std::size_t(i)]);
  }
  fs::create_directories(base / "full");
  fs::create_directories(base / "merged");
  writeSweepSummary((base / "full").string(), all);
  const auto merged = mergeSweepRuns({readSweepRuns((base / "0").string()), readSweepRuns((base / "1").string())});
  writeSweepSummary((base / "merged").string(), merged);
  EXPECT_EQ(readFile(base / "full" / "sweep.md"), readFile(base / "merged" / "sweep.md"));
  EXPECT_EQ(readFile(base / "full" / "sweep.csv"), readFile(base / "merged" / "sweep.csv"));
  EXPECT_NE(readFile(base / "full" / "sweep.md").find("0.650 ± 0.050"), std::string::npos);  // recall over seeds
  EXPECT_TRUE(fs::exists(base / "full" / "sweep_ate.png"));
  EXPECT_TRUE(fs::exists(base / "full" / "sweep_recall_0.png"));
  EXPECT_THROW(mergeSweepRuns({shards[0], shards[0]}), InputError);  // the same run twice
  EXPECT_THROW(readSweepRuns((base / "nope").string()), InputError);
  fs::remove_all(base);
}

TEST(SweepSummary, AggregatesOverSeeds) {
  const auto dir = std::filesystem::temp_directory_path() / "gf_sweep_summary_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  auto res = [](double ate, bool pass) {
    return nlohmann::json{{"passed", pass}, {"metrics", {{"ate_rmse_m", ate}}}, {"timing", nlohmann::json::object()}};
  };
  writeSweepSummary(dir.string(), {{{{"k", "1"}}, 1, 0, res(0.1, true), 0},
                                   {{{"k", "1"}}, 2, 1, res(0.3, false), 0},
                                   {{{"k", "2"}}, 1, 2, nullptr, 1}});
  std::ifstream in(dir / "sweep.md");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("| k=1 | 2 | 50 % | 0.2000 | 0.1000 | 0.3000 |"), std::string::npos) << ss.str();
  EXPECT_NE(ss.str().find("| k=2 | 1 | 0 % |"), std::string::npos) << ss.str();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gf
