// Gauge hold (estimator/backend/marginalizer.hpp holdGauge, movePrior): frame 0 gets back its
// x, y and yaw, the window moves rigidly, and the marginalization prior moved with it is the
// same function of the moved states (so a solve after a hold is the held solve, not pulled back).
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include <ceres/autodiff_cost_function.h>
#include <ceres/problem.h>
#include <ceres/solver.h>
#include <gtest/gtest.h>

#include "estimator/backend/marginalizer.hpp"

namespace gf {
namespace {

Eigen::Vector3d randomVec(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> U(-scale, scale);
  return {U(rng), U(rng), U(rng)};
}

Eigen::Quaterniond smallRotation(std::mt19937_64& rng, double scale) {
  return expSO3(randomVec(rng, scale));
}

/// Relative pose / velocity / bias residual between frames i and j (world-gauge invariant:
/// unchanged by x -> C x + t, q -> C q, v -> C v). Measurements are arbitrary constants.
struct RelativeCost {
  Eigen::Vector3d dp, dv;
  Eigen::Quaterniond dq;
  template <typename T>
  bool operator()(const T* pi, const T* sbi, const T* pj, const T* sbj, T* r) const {
    const PoseView<T> a(pi), b(pj);
    const Eigen::Quaternion<T> qi_inv = a.q.conjugate();
    Eigen::Map<Eigen::Matrix<T, 12, 1>> res(r);
    res.template segment<3>(0) = qi_inv * (b.p - a.p) - dp.cast<T>();
    res.template segment<3>(3) = rotationError(Eigen::Quaternion<T>(dq.cast<T>().conjugate() * qi_inv * b.q));
    const Eigen::Matrix<T, 3, 1> vi(sbi[0], sbi[1], sbi[2]), vj(sbj[0], sbj[1], sbj[2]);
    res.template segment<3>(6) = qi_inv * (vj - vi) - dv.cast<T>();
    for (int k = 0; k < 3; ++k) res[9 + k] = sbj[3 + k] - sbi[3 + k] + sbj[6 + k] - sbi[6 + k];
    return true;
  }
};

/// The relative cost between frames i and j, measured from their states plus noise of `sigma`.
ceres::CostFunction* relativeCost(std::mt19937_64& rng, const Frame& i, const Frame& j, double sigma) {
  const Pose Ti = i.T_w_i(), Tj = j.T_w_i();
  RelativeCost c{Ti.q.conjugate() * (Tj.p - Ti.p) + randomVec(rng, sigma),
                 Ti.q.conjugate() * (j.v() - i.v()) + randomVec(rng, sigma),
                 Ti.q.conjugate() * Tj.q * smallRotation(rng, sigma)};
  return new ceres::AutoDiffCostFunction<RelativeCost, 12, kPoseSize, kSpeedBiasSize, kPoseSize,
                                         kSpeedBiasSize>(new RelativeCost(c));
}

Window randomWindow(std::mt19937_64& rng, int n) {
  Window w;
  for (int k = 0; k < n; ++k) {
    auto f = std::make_unique<Frame>();
    f->id = k;
    f->setPose(Pose(smallRotation(rng, 1.0), randomVec(rng, 3.0)));
    for (double& x : f->sb) x = std::uniform_real_distribution<double>(-0.5, 0.5)(rng);
    w.push(std::move(f));
  }
  return w;
}

/// A prior over frames 1..n-1 from relative costs of a chain, after dropping frame 0.
struct Chain {
  std::vector<std::unique_ptr<ceres::CostFunction>> costs;
  std::shared_ptr<MarginalizationInfo> prior = std::make_shared<MarginalizationInfo>();
  Chain(std::mt19937_64& rng, Window& w) {
    for (std::size_t k = 1; k < w.size(); ++k) {
      costs.emplace_back(relativeCost(rng, w[k - 1], w[k], 0.05));
      prior->addResidualBlock(costs.back().get(), nullptr, {w[k - 1].pose, w[k - 1].sb, w[k].pose, w[k].sb},
                              k == 1 ? std::vector<int>{0, 1} : std::vector<int>{});
    }
    prior->marginalize();
    w.take(0);
  }
};

Eigen::VectorXd priorResidual(const std::shared_ptr<MarginalizationInfo>& prior) {
  MarginalizationFactor f(prior);
  Eigen::VectorXd r(f.num_residuals());
  EXPECT_TRUE(f.Evaluate(f.blocks().data(), r.data(), nullptr));
  return r;
}

// Moves the states away from the prior's linearization point, like a solve does.
void perturb(std::mt19937_64& rng, Window& w) {
  for (std::size_t k = 0; k < w.size(); ++k) {
    const Pose T = w[k].T_w_i();
    w[k].setPose(Pose(smallRotation(rng, 0.2) * T.q, T.p + randomVec(rng, 0.3)));
    w[k].v() += randomVec(rng, 0.2);
  }
}

TEST(GaugeHold, Frame0KeepsXyYawAndTheWindowMovesRigidly) {
  std::mt19937_64 rng(7);
  Window w = randomWindow(rng, 4);
  std::vector<Pose> before;
  std::vector<Eigen::Vector3d> v_body;
  for (std::size_t k = 0; k < w.size(); ++k) {
    before.push_back(w[k].T_w_i());
    v_body.push_back(w[k].T_w_i().q.conjugate() * w[k].v());
  }
  const Pose held(expSO3(Eigen::Vector3d(0.05, -0.03, 2.0)), Eigen::Vector3d(-4.0, 7.0, 1.5));
  holdGauge(w, held);
  const Pose f0 = w[0].T_w_i();
  EXPECT_NEAR(f0.p.x(), held.p.x(), 1e-12);
  EXPECT_NEAR(f0.p.y(), held.p.y(), 1e-12);
  EXPECT_NEAR(f0.p.z(), before[0].p.z(), 1e-12);  // z is left to the solve
  EXPECT_NEAR(std::remainder(yawOf(f0.q) - yawOf(held.q), 2 * M_PI), 0.0, 1e-9);
  for (std::size_t k = 1; k < w.size(); ++k) {
    const Pose rel_old = before[0].inverse() * before[k];
    const Pose rel_new = f0.inverse() * w[k].T_w_i();
    EXPECT_LT((rel_new.p - rel_old.p).norm(), 1e-9) << k;
    EXPECT_LT(logSO3(rel_new.q.conjugate() * rel_old.q).norm(), 1e-9) << k;
  }
  for (std::size_t k = 0; k < w.size(); ++k)  // velocities rotated with the frames
    EXPECT_LT((w[k].T_w_i().q.conjugate() * w[k].v() - v_body[k]).norm(), 1e-9) << k;
}

TEST(GaugeHold, MovedPriorHasTheSameResidualAtTheMovedStates) {
  std::mt19937_64 rng(11);
  Window w = randomWindow(rng, 4);
  Chain chain(rng, w);
  perturb(rng, w);
  const Eigen::VectorXd r_before = priorResidual(chain.prior);
  ASSERT_GT(r_before.norm(), 1e-3);
  const Pose held(expSO3(Eigen::Vector3d(0, 0, -1.2)), Eigen::Vector3d(2.0, -1.0, 0.0));
  holdGauge(w, held, chain.prior.get());
  const Eigen::VectorXd r_after = priorResidual(chain.prior);
  EXPECT_LT((r_after - r_before).norm(), 1e-9 * (1 + r_before.norm()));
}

TEST(GaugeHold, UnmovedPriorDisagreesWithTheHeldWindow) {
  std::mt19937_64 rng(11);
  Window w = randomWindow(rng, 4);
  Chain chain(rng, w);
  perturb(rng, w);
  const Eigen::VectorXd r_before = priorResidual(chain.prior);
  holdGauge(w, Pose(expSO3(Eigen::Vector3d(0, 0, -1.2)), Eigen::Vector3d(2.0, -1.0, 0.0)));
  EXPECT_GT((priorResidual(chain.prior) - r_before).norm(), 1e-2);  // why movePrior exists
}

TEST(GaugeHold, MovedPriorIsTheSameFunctionEverywhere) {
  // r_moved(move(x)) == r_old(x) for states x away from the ones at the hold.
  std::mt19937_64 rng(3);
  Window w = randomWindow(rng, 4);
  Chain chain(rng, w);
  const auto old_prior = std::make_shared<MarginalizationInfo>(*chain.prior);
  GaugeMove g;
  g.C = Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ());
  g.a = Eigen::Vector3d(1, 2, 3);
  g.b = Eigen::Vector3d(-2, 0.5, 3);
  movePrior(*chain.prior, w, g);
  for (int trial = 0; trial < 3; ++trial) {
    perturb(rng, w);
    const Eigen::VectorXd r_old = priorResidual(old_prior);
    for (std::size_t k = 0; k < w.size(); ++k) {
      const Pose T = w[k].T_w_i();
      w[k].setPose(Pose(g.C * T.q, g.C * (T.p - g.a) + g.b));
      w[k].v() = g.C * w[k].v();
    }
    EXPECT_LT((priorResidual(chain.prior) - r_old).norm(), 1e-9 * (1 + r_old.norm())) << trial;
    for (std::size_t k = 0; k < w.size(); ++k) {  // back to the old coordinates
      const Pose T = w[k].T_w_i();
      w[k].setPose(Pose(g.C.conjugate() * T.q, g.C.conjugate() * (T.p - g.b) + g.a));
      w[k].v() = g.C.conjugate() * w[k].v();
    }
  }
}

// Solves prior + a relative cost between the window's last two frames; returns every frame's
// solved pose in frame 0's pose before the solve (unchanged by a rigid move of the states).
std::vector<Pose> solveRelative(Window& w, const std::shared_ptr<MarginalizationInfo>& prior,
                                ceres::CostFunction* last) {
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  const Pose T0_inv = w[0].T_w_i().inverse();
  for (std::size_t k = 0; k < w.size(); ++k) problem.AddParameterBlock(w[k].pose, kPoseSize, newPoseManifold());
  auto* f = new MarginalizationFactor(prior);
  std::unique_ptr<ceres::CostFunction> own(f);
  problem.AddResidualBlock(f, nullptr, f->blocks());
  const std::size_t n = w.size();
  problem.AddResidualBlock(last, nullptr, w[n - 2].pose, w[n - 2].sb, w[n - 1].pose, w[n - 1].sb);
  ceres::Solver::Options so;
  so.max_num_iterations = 50;
  so.function_tolerance = so.gradient_tolerance = so.parameter_tolerance = 1e-14;
  ceres::Solver::Summary sum;
  ceres::Solve(so, &problem, &sum);
  std::vector<Pose> rel;
  for (std::size_t k = 0; k < n; ++k) rel.push_back(T0_inv * w[k].T_w_i());
  return rel;
}

double maxDifference(const std::vector<Pose>& a, const std::vector<Pose>& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    d = std::max({d, (a[k].p - b[k].p).norm(), logSO3(a[k].q.conjugate() * b[k].q).norm()});
  return d;
}

TEST(GaugeHold, SolveAfterAHoldWithTheMovedPriorIsTheUnheldSolveMoved) {
  const Pose held(expSO3(Eigen::Vector3d(0, 0, 2.5)), Eigen::Vector3d(5.0, -3.0, 0.0));
  std::vector<Pose> rel[3];
  for (int variant = 0; variant < 3; ++variant) {  // 0: no hold, 1: moved prior, 2: un-moved
    std::mt19937_64 rng(21);
    Window w = randomWindow(rng, 5);
    Chain chain(rng, w);
    std::unique_ptr<ceres::CostFunction> last(relativeCost(rng, w[w.size() - 2], w.back(), 0.05));
    perturb(rng, w);
    if (variant == 1) holdGauge(w, held, chain.prior.get());
    if (variant == 2) holdGauge(w, held);
    rel[variant] = solveRelative(w, chain.prior, last.get());
  }
  EXPECT_LT(maxDifference(rel[0], rel[1]), 1e-6);
  EXPECT_GT(maxDifference(rel[0], rel[2]), 1.0);  // the un-moved prior pulls the window back
                                                  // (2.5 rad yaw: the whole hold undone)
}

TEST(GaugeHold, MoveKeptBlockChecksSizes) {
  std::mt19937_64 rng(5);
  Window w = randomWindow(rng, 3);
  Chain chain(rng, w);
  EXPECT_THROW(chain.prior->moveKeptBlock(99, Eigen::VectorXd::Zero(7), Eigen::MatrixXd::Identity(6, 6)),
               std::invalid_argument);
  EXPECT_THROW(chain.prior->moveKeptBlock(0, Eigen::VectorXd::Zero(6), Eigen::MatrixXd::Identity(6, 6)),
               std::invalid_argument);
  EXPECT_THROW(chain.prior->moveKeptBlock(0, Eigen::VectorXd::Zero(7), Eigen::MatrixXd::Identity(7, 7)),
               std::invalid_argument);
}

}  // namespace
}  // namespace gf
