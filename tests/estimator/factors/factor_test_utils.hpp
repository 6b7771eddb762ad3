// Test helpers for the factors: random states and an autodiff-vs-central-numeric-diff check.
#pragma once

#include <random>
#include <vector>

#include <ceres/autodiff_cost_function.h>
#include <ceres/numeric_diff_cost_function.h>
#include <gtest/gtest.h>

#include "estimator/factors/pose_manifold.hpp"

namespace gf::test {

inline Eigen::Vector3d randomVec(std::mt19937_64* rng, double scale) {
  std::uniform_real_distribution<double> U(-scale, scale);
  return {U(*rng), U(*rng), U(*rng)};
}

inline Eigen::Quaterniond randomRotation(std::mt19937_64* rng) {
  std::normal_distribution<double> N(0.0, 1.0);
  return Eigen::Quaterniond(N(*rng), N(*rng), N(*rng), N(*rng)).normalized();
}

/// A 7-block pose.
struct PoseBlock {
  double x[7];
  PoseBlock(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) { poseToBlock(p, q, x); }
  Eigen::Vector3d p() const { return Eigen::Vector3d(x[0], x[1], x[2]); }
  Eigen::Quaterniond q() const { return Eigen::Quaterniond(x[6], x[3], x[4], x[5]); }
};

/// Evaluate cost (residuals + ambient Jacobians) at params.
inline void evaluate(const ceres::CostFunction& cost, const std::vector<double*>& params, std::vector<double>* r,
                     std::vector<std::vector<double>>* J) {
  r->assign(cost.num_residuals(), 0.0);
  J->clear();
  std::vector<double*> jp;
  for (int32_t s : cost.parameter_block_sizes()) J->emplace_back(cost.num_residuals() * s, 0.0);
  for (auto& j : *J) jp.push_back(j.data());
  ASSERT_TRUE(cost.Evaluate(params.data(), r->data(), jp.data()));
}

/// Autodiff and central numeric differentiation of the same functor agree at params
/// (element-wise, relative to the largest Jacobian entry of each block).
template <typename Functor, int NR, int... Ns>
void expectAutodiffMatchesNumeric(const Functor& f, const std::vector<double*>& params, double rel_tol = 1e-6) {
  ceres::AutoDiffCostFunction<Functor, NR, Ns...> ad(new Functor(f));
  ceres::NumericDiffCostFunction<Functor, ceres::CENTRAL, NR, Ns...> nd(new Functor(f));
  std::vector<double> ra, rn;
  std::vector<std::vector<double>> Ja, Jn;
  evaluate(ad, params, &ra, &Ja);
  evaluate(nd, params, &rn, &Jn);
  for (size_t i = 0; i < ra.size(); ++i) EXPECT_NEAR(ra[i], rn[i], 1e-12 * (1.0 + std::abs(ra[i])));
  for (size_t b = 0; b < Ja.size(); ++b) {
    double scale = 1.0;
    for (double v : Ja[b]) scale = std::max(scale, std::abs(v));
    double max_err = 0.0;
    for (size_t k = 0; k < Ja[b].size(); ++k) max_err = std::max(max_err, std::abs(Ja[b][k] - Jn[b][k]));
    EXPECT_LT(max_err, rel_tol * scale) << "block " << b << " (scale " << scale << ")";
  }
}

}  // namespace gf::test
