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
}

TEST(SweepSummary, AggregatesOverSeeds) {
  const auto dir = std::filesystem::temp_directory_path() / "gf_sweep_summary_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  auto res = [](double ate, bool pass) {
    return nlohmann::json{{"passed", pass}, {"metrics", {{"ate_rmse_m", ate}}}, {"timing", nlohmann::json::object()}};
  };
  writeSweepSummary(dir.string(), {{{{"k", "1"}}, 1, 0, res(0.1, true)},
                                   {{{"k", "1"}}, 2, 1, res(0.3, false)},
                                   {{{"k", "2"}}, 1, 2, nullptr}});
  std::ifstream in(dir / "sweep.md");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("| k=1 | 2 | 50 % | 0.2000 | 0.1000 | 0.3000 |"), std::string::npos) << ss.str();
  EXPECT_NE(ss.str().find("| k=2 | 1 | 0 % |"), std::string::npos) << ss.str();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gf
