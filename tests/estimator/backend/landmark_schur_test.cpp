#include "estimator/backend/landmark_schur.hpp"

#include <random>

#include <gtest/gtest.h>

#include "estimator/backend/marginalizer.hpp"

namespace gf {
namespace {

// Information (H = J^T J, g = J^T r) of a prior over the given block order.
void information(const MarginalizationInfo& m, const std::vector<double*>& order, Eigen::MatrixXd* H,
                 Eigen::VectorXd* g) {
  const auto kept = m.keptBlocks();
  std::vector<int> off(kept.size());
  int o = 0;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    off[k] = o;
    o += m.keptTangentSizes()[k];
  }
  const Eigen::MatrixXd& J = m.linearizedJacobian();
  const Eigen::MatrixXd Hf = J.transpose() * J;
  const Eigen::VectorXd gf_ = J.transpose() * m.linearizedResidual();
  const int n = static_cast<int>(order.size()) * 6;
  H->setZero(n, n);
  g->setZero(n);
  for (std::size_t a = 0; a < order.size(); ++a) {
    const auto ia = std::find(kept.begin(), kept.end(), order[a]);
    if (ia == kept.end()) continue;
    const int oa = off[static_cast<std::size_t>(ia - kept.begin())];
    g->segment<6>(6 * static_cast<int>(a)) = gf_.segment<6>(oa);
    for (std::size_t b = 0; b < order.size(); ++b) {
      const auto ib = std::find(kept.begin(), kept.end(), order[b]);
      if (ib == kept.end()) continue;
      H->block<6, 6>(6 * static_cast<int>(a), 6 * static_cast<int>(b)) =
          Hf.block<6, 6>(oa, off[static_cast<std::size_t>(ib - kept.begin())]);
    }
  }
}

TEST(LandmarkSchur, SamePriorAsDenseMarginalization) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const Pose T_i_c(Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX())),
                   Eigen::Vector3d(0.1, 0, 0.2));
  Window w;
  for (int k = 0; k < 4; ++k) {
    auto f = std::make_unique<Frame>();
    f->id = static_cast<FrameId>(k + 1);
    f->setPose(Pose(expSO3(Eigen::Vector3d(0, 0, 0.05 * k)), Eigen::Vector3d(0.2 * k, 0.02 * k, 0)));
    w.push(std::move(f));
  }
  FeatureManager fm(FeatureManagerOptions{});
  const CameraPoses T = w.cameraPoses(T_i_c);
  std::vector<FrameFeatures> ff(4);
  for (int p = 0; p < 30; ++p) {
    const Eigen::Vector3d P_w(3 + 2 * u(rng), 2 * u(rng), 0.5 + u(rng));
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d P = T.at(static_cast<FrameId>(k + 1)).inverse() * P_w;
      FeatureObs o;
      o.id = p;
      o.xy1 = P / P.z() + Eigen::Vector3d(0.003 * u(rng), 0.003 * u(rng), 0);  // some residual
      o.depth_m = k == 0 && p % 2 == 0 ? P.z() * 1.01 : 0.0;
      ff[static_cast<std::size_t>(k)].features.push_back(o);
    }
  }
  for (int k = 0; k < 4; ++k) fm.addFrame(static_cast<FrameId>(k + 1), ff[static_cast<std::size_t>(k)]);
  fm.initDepths(T);
  ASSERT_EQ(fm.landmarks().size(), 30u);
  for (auto& kv : fm.landmarks()) {  // slightly wrong depths: non-zero gradients
    ASSERT_TRUE(kv.second.initialised);
    kv.second.inv_depth[0] *= 1.0 + 0.02 * u(rng);
  }
  std::vector<int> ids;
  for (const auto& kv : fm.landmarks()) ids.push_back(kv.first);

  double tic[7];
  poseToBlock(T_i_c.p, T_i_c.q, tic);
  Eigen::MatrixXd H[2];
  Eigen::VectorXd g[2];
  for (int path = 0; path < 2; ++path) {
    EstimatorOptions o;
    o.use_wheel = false;
    o.use_planar = false;
    o.marg_schur_landmarks = path == 1;
    FactorContext c;
    c.opt = &o;
    c.T_i_c = tic;
    auto prior = marginalizeOldest(c, w, fm, ids, nullptr);
    ASSERT_TRUE(prior && prior->ready());
    information(*prior, {w[1].pose, w[2].pose, w[3].pose}, &H[path], &g[path]);
  }
  EXPECT_GT(H[0].norm(), 1.0);
  EXPECT_LT((H[0] - H[1]).norm(), 1e-6 * H[0].norm());
  EXPECT_LT((g[0] - g[1]).norm(), 1e-6 * (1 + g[0].norm()));
}

}  // namespace
}  // namespace gf
