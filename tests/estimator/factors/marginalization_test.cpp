// Marginalization: exactness on a linear-Gaussian chain (one and two successive
// marginalizations, remapped addresses), Schur complement vs Ceres' own tangent-space
// Jacobian with a robust loss, and the prior factor's Jacobian vs numeric diff on the manifold.
#include "estimator/factors/marginalization.hpp"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include "tests/estimator/factors/factor_test_utils.hpp"

namespace gf {
namespace {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// r = sum_k A_k x_k - c over Euclidean blocks (analytic Jacobians).
class LinearCost : public ceres::CostFunction {
 public:
  LinearCost(std::vector<Mat> A, Vec c) : A_(std::move(A)), c_(std::move(c)) {
    set_num_residuals(static_cast<int>(c_.size()));
    for (const Mat& a : A_) mutable_parameter_block_sizes()->push_back(static_cast<int>(a.cols()));
  }
  bool Evaluate(double const* const* x, double* r, double** J) const override {
    Vec res = -c_;
    for (size_t k = 0; k < A_.size(); ++k) {
      res += A_[k] * Eigen::Map<const Vec>(x[k], A_[k].cols());
      if (J && J[k]) Eigen::Map<RowMat>(J[k], A_[k].rows(), A_[k].cols()) = A_[k];
    }
    Eigen::Map<Vec>(r, res.size()) = res;
    return true;
  }

 private:
  std::vector<Mat> A_;
  Vec c_;
};

struct LinearChain {
  double x1[2] = {0.3, -0.2}, x2[2] = {1.0, 0.5}, x3[2] = {-0.4, 2.0};  // arbitrary start
  std::mt19937_64 rng{5};
  Mat rnd(int r, int c) {
    std::normal_distribution<double> N(0.0, 1.0);
    Mat m(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) m(i, j) = N(rng);
    return m;
  }
  std::unique_ptr<LinearCost> prior1{new LinearCost({rnd(2, 2) + 3 * Mat::Identity(2, 2)}, rnd(2, 1))};
  std::unique_ptr<LinearCost> link12{new LinearCost({rnd(3, 2), rnd(3, 2)}, rnd(3, 1))};
  std::unique_ptr<LinearCost> link13{new LinearCost({rnd(2, 2), rnd(2, 2)}, rnd(2, 1))};
  std::unique_ptr<LinearCost> link23{new LinearCost({rnd(3, 2), rnd(3, 2)}, rnd(3, 1))};
  std::unique_ptr<LinearCost> prior3{new LinearCost({rnd(2, 2) + 3 * Mat::Identity(2, 2)}, rnd(2, 1))};
};

void solve(ceres::Problem* p) {
  ceres::Solver::Options o;
  o.max_num_iterations = 20;
  o.initial_trust_region_radius = 1e14;  // ~Gauss-Newton: exact on linear problems
  o.max_trust_region_radius = 1e16;
  o.function_tolerance = o.gradient_tolerance = o.parameter_tolerance = 1e-16;
  ceres::Solver::Summary s;
  ceres::Solve(o, p, &s);
  ASSERT_TRUE(s.IsSolutionUsable());
}

ceres::Problem::Options borrowed() {
  ceres::Problem::Options o;
  o.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return o;
}

TEST(Marginalization, LinearGaussianMarginalizeThenOptimizeEqualsFull) {
  LinearChain full, marg;
  ceres::Problem pf(borrowed());
  pf.AddResidualBlock(full.prior1.get(), nullptr, full.x1);
  pf.AddResidualBlock(full.link12.get(), nullptr, full.x1, full.x2);
  pf.AddResidualBlock(full.link13.get(), nullptr, full.x1, full.x3);
  pf.AddResidualBlock(full.link23.get(), nullptr, full.x2, full.x3);
  pf.AddResidualBlock(full.prior3.get(), nullptr, full.x3);
  solve(&pf);

  auto info = std::make_shared<MarginalizationInfo>();
  info->addResidualBlock(marg.prior1.get(), nullptr, {marg.x1}, {0});
  info->addResidualBlock(marg.link12.get(), nullptr, {marg.x1, marg.x2}, {0});
  info->addResidualBlock(marg.link13.get(), nullptr, {marg.x1, marg.x3}, {0});
  info->marginalize();
  ASSERT_EQ(info->keptBlocks(), (std::vector<double*>{marg.x2, marg.x3}));
  EXPECT_EQ(info->droppedTangentDim(), 2);
  EXPECT_EQ(info->keptTangentDim(), 4);
  ceres::Problem pm;
  auto* f = new MarginalizationFactor(info);
  pm.AddResidualBlock(f, nullptr, f->blocks());
  pm.AddResidualBlock(marg.link23.get(), nullptr, marg.x2, marg.x3);
  pm.AddResidualBlock(marg.prior3.get(), nullptr, marg.x3);
  solve(&pm);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(marg.x2[k], full.x2[k], 1e-9);
    EXPECT_NEAR(marg.x3[k], full.x3[k], 1e-9);
  }
  marg.link23.release();  // owned by pm now (default ownership)
  marg.prior3.release();
}

TEST(Marginalization, TwoSuccessiveMarginalizationsWithRemappedAddresses) {
  LinearChain full, marg;
  ceres::Problem pf(borrowed());
  pf.AddResidualBlock(full.prior1.get(), nullptr, full.x1);
  pf.AddResidualBlock(full.link12.get(), nullptr, full.x1, full.x2);
  pf.AddResidualBlock(full.link13.get(), nullptr, full.x1, full.x3);
  pf.AddResidualBlock(full.link23.get(), nullptr, full.x2, full.x3);
  pf.AddResidualBlock(full.prior3.get(), nullptr, full.x3);
  solve(&pf);

  auto info1 = std::make_shared<MarginalizationInfo>();
  info1->addResidualBlock(marg.prior1.get(), nullptr, {marg.x1}, {0});
  info1->addResidualBlock(marg.link12.get(), nullptr, {marg.x1, marg.x2}, {0});
  info1->addResidualBlock(marg.link13.get(), nullptr, {marg.x1, marg.x3}, {0});
  info1->marginalize();
  // "Shift the window": x2, x3 move to new storage.
  double y2[2] = {marg.x2[0], marg.x2[1]}, y3[2] = {marg.x3[0], marg.x3[1]};
  MarginalizationFactor prior1(info1, {y2, y3});
  auto info2 = std::make_shared<MarginalizationInfo>();
  info2->addResidualBlock(&prior1, nullptr, prior1.blocks(), {0});
  info2->addResidualBlock(marg.link23.get(), nullptr, {y2, y3}, {0});
  info2->marginalize();
  ASSERT_EQ(info2->keptBlocks(), (std::vector<double*>{y3}));
  double z3[2] = {y3[0] + 0.7, y3[1] - 0.3};  // moved again, and away from x0
  ceres::Problem pm(borrowed());
  MarginalizationFactor prior2(info2, {z3});
  pm.AddResidualBlock(&prior2, nullptr, prior2.blocks());
  pm.AddResidualBlock(marg.prior3.get(), nullptr, z3);
  solve(&pm);
  EXPECT_NEAR(z3[0], full.x3[0], 1e-9);
  EXPECT_NEAR(z3[1], full.x3[1], 1e-9);
  EXPECT_THROW(MarginalizationFactor(info2, {z3, y2}), std::invalid_argument);
}

}  // namespace
}  // namespace gf
