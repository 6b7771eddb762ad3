// Accelerometer-bias prior (backend/bias_prior.hpp): b_a ~ N(0, sigma^2) as the seed of the
// marginalization prior, on the speed-bias block only.
#include "estimator/backend/bias_prior.hpp"

#include <gtest/gtest.h>

namespace gf {
namespace {

double priorCost(const std::shared_ptr<MarginalizationInfo>& info, const double* sb) {
  MarginalizationFactor f(info);
  EXPECT_EQ(f.num_residuals(), 9);
  const double* params[] = {sb};
  double r[9];
  EXPECT_TRUE(f.Evaluate(params, r, nullptr));
  double c = 0;
  for (double v : r) c += v * v;
  return c;
}

TEST(AccBiasPrior, WhitenedBiasAboutZeroOnTheSpeedBiasBlockOnly) {
  Frame f;
  f.sb[3] = 0.05;  // the estimate at initialization does not move the prior's mean (zero)
  f.sb[4] = -0.02;
  const auto info = accBiasPrior(f, 0.1);
  ASSERT_TRUE(info->ready());
  ASSERT_EQ(info->keptBlocks().size(), 1u);
  EXPECT_EQ(info->keptBlocks()[0], f.sb);
  EXPECT_EQ(info->keptAmbientSizes()[0], kSpeedBiasSize);
  double sb[kSpeedBiasSize] = {0.5, -0.3, 0.1, 0.1, 0.1, 0.1, 0.01, 0.02, 0.03};
  EXPECT_NEAR(priorCost(info, sb), 3.0, 1e-9);  // (0.1 / 0.1)^2 per axis; v and b_g are free
  for (double& v : sb) v = 0;
  sb[0] = 2.0;
  sb[8] = 0.5;
  EXPECT_NEAR(priorCost(info, sb), 0.0, 1e-9);
}

TEST(AccBiasPrior, CostFunctionMatchesTheSigma) {
  std::unique_ptr<ceres::CostFunction> c(newAccBiasPriorCost(0.2));
  double sb[kSpeedBiasSize] = {1, 1, 1, 0.2, -0.4, 0.0, 1, 1, 1};
  const double* params[] = {sb};
  double r[3];
  ASSERT_TRUE(c->Evaluate(params, r, nullptr));
  EXPECT_NEAR(r[0], 1.0, 1e-12);
  EXPECT_NEAR(r[1], -2.0, 1e-12);
  EXPECT_NEAR(r[2], 0.0, 1e-12);
}

}  // namespace
}  // namespace gf
