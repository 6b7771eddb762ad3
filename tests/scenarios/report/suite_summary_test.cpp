#include "scenarios/report/suite_summary.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace gf {
namespace {

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(SuiteSummary, EscapesXml) {
  EXPECT_EQ(xmlEscape("a<b & \"c\">'"), "a&lt;b &amp; &quot;c&quot;&gt;&apos;");
}

TEST(SuiteSummary, OneJUnitCasePerCheckAndFailuresCounted) {
  const auto dir = std::filesystem::temp_directory_path() / "gf_suite_summary_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  SuiteEntry ok{"a.yaml", "", 0, true,
                {{"scenario", "a"}, {"passed", true}, {"metrics", {{"ate_rmse_m", 0.05}, {"init_mode", "visual"}}},
                 {"checks", {{{"name", "accuracy.ate_rmse_m"}, {"passed", true}, {"detail", "ok"}},
                             {{"name", "init.mode"}, {"passed", true}, {"detail", "ok"}}}}}};
  SuiteEntry bad{"b.yaml", "", 1, false,
                 {{"scenario", "b"}, {"passed", false}, {"metrics", {{"ate_rmse_m", 0.5}, {"init_mode", nullptr}}},
                  {"checks", {{{"name", "accuracy.ate_rmse_m"}, {"passed", false}, {"detail", "0.5 > 0.1 <m>"}}}}}};
  SuiteEntry crashed{"c.yaml", "", 2, true, nullptr};
  writeSuiteSummary(dir.string(), {ok, bad, crashed}, 12.5, 2);
  const std::string xml = slurp((dir / "junit.xml").string());
  EXPECT_NE(xml.find("<testsuite name=\"a\" tests=\"2\" failures=\"0\">"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<testsuite name=\"b\" tests=\"1\" failures=\"1\">"), std::string::npos) << xml;
  EXPECT_NE(xml.find("0.5 &gt; 0.1 &lt;m&gt;"), std::string::npos) << xml;
  EXPECT_NE(xml.find("without results.json"), std::string::npos) << xml;
  const auto j = nlohmann::json::parse(slurp((dir / "summary.json").string()));
  EXPECT_EQ(j["runs"].size(), 3u);
  EXPECT_EQ(j["jobs"], 2);
  const std::string md = slurp((dir / "summary.md").string());
  EXPECT_NE(md.find("| b | no | **FAIL** | 0.500 |"), std::string::npos) << md;
  EXPECT_NE(md.find("**ERROR** (exit 2)"), std::string::npos) << md;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gf
