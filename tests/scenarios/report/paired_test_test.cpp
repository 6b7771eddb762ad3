#include "scenarios/report/paired_test.hpp"

#include <gtest/gtest.h>

namespace gf {
namespace {

TEST(PairedTest, WilcoxonMatchesThePublishedExample) {
  // Hollander & Wolfe's depression scores (R's wilcox.test example): x - y, paired, two-sided
  // exact p = 0.03906 (V = 40 of 45).
  const double x[] = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const double y[] = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  std::vector<double> d;
  d.reserve(9);
  for (int i = 0; i < 9; ++i) d.push_back(x[i] - y[i]);
  EXPECT_NEAR(wilcoxonSignedRankP(d), 0.0390625, 1e-9);
  EXPECT_DOUBLE_EQ(signedRankBalance(d), 40.0 - 5.0);
}

TEST(PairedTest, WilcoxonExtremesZerosAndTies) {
  std::vector<double> up;
  up.reserve(10);
  for (int i = 1; i <= 10; ++i) up.push_back(0.1 * i);
  EXPECT_NEAR(wilcoxonSignedRankP(up), 2.0 / 1024.0, 1e-12);  // every pair moved the same way
  std::vector<double> down = up;
  for (double& v : down) v = -v;
  EXPECT_NEAR(wilcoxonSignedRankP(down), 2.0 / 1024.0, 1e-12);
  EXPECT_LT(signedRankBalance(down), 0);
  EXPECT_DOUBLE_EQ(wilcoxonSignedRankP({0, 0, 0}), 1.0);  // identical runs: no evidence
  EXPECT_DOUBLE_EQ(wilcoxonSignedRankP({}), 1.0);
  // All tied and positive: 2 x (1/2)^6, as without ties; zeros are dropped first.
  EXPECT_NEAR(wilcoxonSignedRankP({1, 1, 1, 1, 1, 1, 0, 0}), 2.0 / 64.0, 1e-12);
  // Balanced signs: nothing to see.
  EXPECT_DOUBLE_EQ(wilcoxonSignedRankP({1, -1, 2, -2}), 1.0);
  // Large n stays finite (probabilities, not counts).
  std::vector<double> many;
  many.reserve(200);
  for (int i = 0; i < 200; ++i) many.push_back((i % 3 == 0 ? -1 : 1) * (i + 1.0));
  const double p = wilcoxonSignedRankP(many);
  EXPECT_GT(p, 0.0);
  EXPECT_LT(p, 1e-3);
}

TEST(PairedTest, McNemarExact) {
  EXPECT_NEAR(mcnemarExactP(0, 6), 2.0 / 64.0, 1e-12);
  EXPECT_NEAR(mcnemarExactP(6, 0), 2.0 / 64.0, 1e-12);
  EXPECT_DOUBLE_EQ(mcnemarExactP(3, 3), 1.0);
  EXPECT_DOUBLE_EQ(mcnemarExactP(0, 0), 1.0);
  EXPECT_NEAR(mcnemarExactP(1, 9), 2.0 * 11.0 / 1024.0, 1e-12);
}

TEST(PairedTest, HolmStepDown) {
  const auto a = holmAdjust({0.01, 0.04, 0.03});
  EXPECT_NEAR(a[0], 0.03, 1e-12);
  EXPECT_NEAR(a[1], 0.06, 1e-12);  // monotone: never below the previous step
  EXPECT_NEAR(a[2], 0.06, 1e-12);
  EXPECT_DOUBLE_EQ(holmAdjust({0.6, 0.9})[1], 1.0);  // capped at 1
  EXPECT_TRUE(holmAdjust({}).empty());
}

}  // namespace
}  // namespace gf
