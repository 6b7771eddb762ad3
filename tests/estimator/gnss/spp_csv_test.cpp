#include "estimator/gnss/spp_csv.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "estimator/gnss/gnss_time.hpp"

namespace gf::gnss {
namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out(1);
  for (char c : s) {
    if (c == ',') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

TEST(SppCsvTest, UnsolvedEpochHasNanInEveryNumericColumn) {
  SppResult r;
  r.gps_time_s = fromWeekTow(2012, 43200.0);
  r.status = "too few satellites (3 < 4)";
  const std::vector<std::string> f = split(sppCsvRow(r));
  ASSERT_EQ(f.size(), split(kSppCsvHeader).size());
  EXPECT_EQ(f.front(), "2012");
  EXPECT_EQ(f[1], "43200.000");
  for (std::size_t i = 2; i + 1 < f.size(); ++i) EXPECT_EQ(f[i], "nan") << "column " << i;
  EXPECT_EQ(f.back(), r.status);
}

TEST(SppCsvTest, SolvedEpochFillsTheColumnsOfTheHeader) {
  SppResult r;
  r.valid = true;
  r.status = "ok";
  r.gps_time_s = fromWeekTow(2012, 10.5);
  r.pos_ecef_m = Eigen::Vector3d(1e6, 2e6, 3e6);
  r.clock_bias_m[GnssSystem::GPS] = 12.5;
  r.n_sats = 9;
  const std::vector<std::string> f = split(sppCsvRow(r));
  const std::vector<std::string> h = split(kSppCsvHeader);
  ASSERT_EQ(f.size(), h.size());
  EXPECT_EQ(f[2], "1000000.0000");
  EXPECT_EQ(f[8], "9");
  EXPECT_EQ(f[13], "12.500");  // clk_gps_m
  EXPECT_EQ(f[14], "nan");     // no Galileo clock
  EXPECT_EQ(f[16], "nan");     // no velocity
  EXPECT_EQ(f.back(), "ok");
}

}  // namespace
}  // namespace gf::gnss
