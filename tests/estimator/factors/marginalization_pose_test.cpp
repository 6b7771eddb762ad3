// Marginalization with pose blocks (PoseManifold) and robust losses: the Schur complement
// equals the one built from Ceres' own tangent-space, robustified Jacobian; the prior factor's
// residual and Jacobian match numeric differentiation through the manifold.
#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include "estimator/factors/marginalization.hpp"
#include "estimator/types/pose.hpp"
#include "tests/estimator/factors/factor_test_utils.hpp"

namespace gf {
namespace {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Relative pose measurement T_a^-1 T_b = (p_ab, q_ab); with a fixed identity "a" it is a prior.
struct RelPose {
  Eigen::Vector3d p_ab;
  Eigen::Quaterniond q_ab;
  double w;  // 1 / std
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    const PoseView<T> A(a), B(b);
    const Eigen::Quaternion<T> qa(A.q), qb(B.q);
    const Eigen::Matrix<T, 3, 1> dp = qa.conjugate() * (Eigen::Matrix<T, 3, 1>(B.p) - Eigen::Matrix<T, 3, 1>(A.p));
    const Eigen::Matrix<T, 3, 1> e = rotationError(Eigen::Quaternion<T>(q_ab.cast<T>().conjugate() * qa.conjugate() * qb));
    for (int k = 0; k < 3; ++k) {
      r[k] = T(w) * (dp[k] - T(p_ab[k]));
      r[3 + k] = T(w) * e[k];
    }
    return true;
  }
};

/// Landmark l (world, 3) seen from pose a: R^T (l - p) = m.
struct LandmarkObs {
  Eigen::Vector3d m;
  template <typename T>
  bool operator()(const T* a, const T* l, T* r) const {
    const PoseView<T> A(a);
    const Eigen::Matrix<T, 3, 1> pl = Eigen::Quaternion<T>(A.q).conjugate() * (Eigen::Matrix<T, 3, 1>(l) - Eigen::Matrix<T, 3, 1>(A.p));
    for (int k = 0; k < 3; ++k) r[k] = T(10) * (pl[k] - T(m[k]));
    return true;
  }
};

struct PoseGraph {
  test::PoseBlock origin{Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()};
  test::PoseBlock P[3] = {origin, origin, origin};
  double L[3] = {2.0, 1.0, 0.5};
  std::vector<std::unique_ptr<ceres::CostFunction>> costs;
  ceres::HuberLoss huber{0.5};
  ceres::CauchyLoss cauchy{1.0};
  struct Term {
    ceres::CostFunction* cost;
    ceres::LossFunction* loss;
    std::vector<double*> blocks;
  };
  std::vector<Term> touching0, others;

  PoseGraph() {
    std::mt19937_64 rng(17);
    for (auto& p : P) p = test::PoseBlock(test::randomVec(&rng, 2.0), test::randomRotation(&rng));
    const auto rel = [&](double w) {
      costs.emplace_back(new ceres::AutoDiffCostFunction<RelPose, 6, 7, 7>(
          new RelPose{test::randomVec(&rng, 1.0), expSO3(test::randomVec(&rng, 0.5)), w}));
      return costs.back().get();
    };
    const auto obs = [&]() {
      costs.emplace_back(new ceres::AutoDiffCostFunction<LandmarkObs, 3, 7, 3>(new LandmarkObs{test::randomVec(&rng, 2.0)}));
      return costs.back().get();
    };
    touching0 = {{rel(3.0), nullptr, {origin.x, P[0].x}},   // prior on P0 (origin held constant)
                 {rel(2.0), &huber, {P[0].x, P[1].x}},      // large residual: Huber outlier region
                 {rel(0.1), &cauchy, {P[0].x, P[2].x}},     // small residual: Cauchy inlier region
                 {obs(), nullptr, {P[0].x, L}}};
    others = {{rel(1.0), nullptr, {P[1].x, P[2].x}}, {obs(), nullptr, {P[1].x, L}}};
  }
};

// H and g over [P0, P1, P2, L] from Ceres' Problem::Evaluate (tangent space, robustified).
void ceresNormalEquations(PoseGraph* g, Mat* H, Vec* grad) {
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  std::vector<ceres::ResidualBlockId> ids;
  for (auto& t : g->touching0) ids.push_back(problem.AddResidualBlock(t.cost, t.loss, t.blocks));
  problem.SetManifold(g->origin.x, newPoseManifold());
  problem.SetParameterBlockConstant(g->origin.x);
  for (auto& p : g->P) problem.SetManifold(p.x, newPoseManifold());
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = {g->P[0].x, g->P[1].x, g->P[2].x, g->L};
  eo.residual_blocks = ids;
  std::vector<double> r;
  ceres::CRSMatrix crs;
  ASSERT_TRUE(problem.Evaluate(eo, nullptr, &r, nullptr, &crs));
  Mat J = Mat::Zero(crs.num_rows, crs.num_cols);
  for (int i = 0; i < crs.num_rows; ++i)
    for (int k = crs.rows[i]; k < crs.rows[i + 1]; ++k) J(i, crs.cols[k]) = crs.values[k];
  const Vec rv = Eigen::Map<Vec>(r.data(), r.size());
  *H = J.transpose() * J;
  *grad = J.transpose() * rv;
}

std::shared_ptr<MarginalizationInfo> marginalizeP0(PoseGraph* g) {
  auto info = std::make_shared<MarginalizationInfo>();
  info->setConstant(g->origin.x);
  for (auto& t : g->touching0) {
    std::vector<int> drop;
    for (size_t k = 0; k < t.blocks.size(); ++k)
      if (t.blocks[k] == g->P[0].x) drop.push_back(static_cast<int>(k));
    info->addResidualBlock(t.cost, t.loss, t.blocks, drop);
  }
  info->marginalize();
  return info;
}

TEST(MarginalizationPose, SchurComplementMatchesCeresJacobianWithRobustLoss) {
  PoseGraph g;
  Mat H;
  Vec grad;
  ceresNormalEquations(&g, &H, &grad);
  ASSERT_EQ(H.rows(), 21);
  const auto info = marginalizeP0(&g);
  ASSERT_EQ(info->keptBlocks(), (std::vector<double*>{g.P[1].x, g.P[2].x, g.L}));
  EXPECT_EQ(info->keptTangentSizes(), (std::vector<int>{6, 6, 3}));
  const Mat Hmm = H.topLeftCorner(6, 6), Hrm = H.bottomLeftCorner(15, 6);
  const Mat Hs = H.bottomRightCorner(15, 15) - Hrm * Hmm.inverse() * Hrm.transpose();
  const Vec gs = grad.tail(15) - Hrm * Hmm.inverse() * grad.head(6);
  const Mat& J0 = info->linearizedJacobian();
  const Vec& r0 = info->linearizedResidual();
  EXPECT_LT((J0.transpose() * J0 - Hs).norm(), 1e-9 * Hs.norm());
  EXPECT_LT((J0.transpose() * r0 - gs).norm(), 1e-9 * (1.0 + gs.norm()));
  // The losses matter here: the Huber term is in its outlier region, and ignoring the losses
  // gives a clearly different prior.
  double r6[6];
  const double* hb[2] = {g.P[0].x, g.P[1].x};
  g.touching0[1].cost->Evaluate(hb, r6, nullptr);
  const double huber_sq = Eigen::Map<Eigen::Matrix<double, 6, 1>>(r6).squaredNorm();
  EXPECT_GT(huber_sq, 4 * 0.25);
  MarginalizationInfo plain;
  plain.setConstant(g.origin.x);
  for (auto& t : g.touching0) plain.addResidualBlock(t.cost, nullptr, t.blocks, {t.blocks[0] == g.P[0].x ? 0 : 1});
  plain.marginalize();
  const Mat& Jp = plain.linearizedJacobian();
  EXPECT_GT((Jp.transpose() * Jp - Hs).norm(), 1e-2 * Hs.norm());
}

TEST(MarginalizationPose, FactorResidualAndJacobianMatchNumericThroughManifold) {
  PoseGraph g;
  const auto info = marginalizeP0(&g);
  // Remapped, perturbed copies of the kept blocks.
  std::mt19937_64 rng(23);
  PoseManifold M;
  double x1[7], x2[7], l[3];
  Vec d(6);
  d << test::randomVec(&rng, 0.3), test::randomVec(&rng, 0.2);
  M.Plus(g.P[1].x, d.data(), x1);
  d << test::randomVec(&rng, 0.3), test::randomVec(&rng, 0.2);
  M.Plus(g.P[2].x, d.data(), x2);
  for (int k = 0; k < 3; ++k) l[k] = g.L[k] + 0.1 * (k + 1);
  MarginalizationFactor f(info, {x1, x2, l});
  const std::vector<double*> params = f.blocks();
  std::vector<double> r;
  std::vector<std::vector<double>> Ja;
  test::evaluate(f, params, &r, &Ja);
  const int n = static_cast<int>(r.size());
  const double h = 1e-6;
  for (int b = 0; b < 3; ++b) {
    const int na = info->keptAmbientSizes()[b], nt = info->keptTangentSizes()[b];
    RowMat P = RowMat::Identity(na, nt);
    if (na == 7) M.PlusJacobian(params[b], P.data());
    const Mat Jt = Eigen::Map<RowMat>(Ja[b].data(), n, na) * P;
    Mat Jn(n, nt);
    for (int i = 0; i < nt; ++i) {
      std::vector<double> orig(params[b], params[b] + na), xp(na), xm(na);
      Vec e = Vec::Unit(nt, i) * h, em = -e;
      if (na == 7) {
        M.Plus(orig.data(), e.data(), xp.data());
        M.Plus(orig.data(), em.data(), xm.data());
      } else {
        for (int k = 0; k < na; ++k) { xp[k] = orig[k] + e[k]; xm[k] = orig[k] - e[k]; }
      }
      std::vector<double> rp(n), rm(n);
      std::copy(xp.begin(), xp.end(), params[b]);
      f.Evaluate(params.data(), rp.data(), nullptr);
      std::copy(xm.begin(), xm.end(), params[b]);
      f.Evaluate(params.data(), rm.data(), nullptr);
      std::copy(orig.begin(), orig.end(), params[b]);
      for (int k = 0; k < n; ++k) Jn(k, i) = (rp[k] - rm[k]) / (2 * h);
    }
    EXPECT_LT((Jt - Jn).norm(), 1e-6 * (1.0 + Jt.norm())) << "block " << b;
  }
  // At the linearisation point the residual is r0 and the tangent Jacobian is J0.
  MarginalizationFactor f0(info);
  test::evaluate(f0, f0.blocks(), &r, &Ja);
  EXPECT_LT((Eigen::Map<Vec>(r.data(), n) - info->linearizedResidual()).norm(), 1e-12);
  RowMat P(7, 6);
  M.PlusJacobian(g.P[1].x, P.data());
  EXPECT_LT((Eigen::Map<RowMat>(Ja[0].data(), n, 7) * P - info->linearizedJacobian().leftCols(6)).norm(), 1e-7);
}

}  // namespace
}  // namespace gf
