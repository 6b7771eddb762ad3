// Marginalization of a sliding window (Schur complement) and the resulting linear prior.
//
// Usage (back-end):
//   auto info = std::make_shared<MarginalizationInfo>();
//   info->addResidualBlock(cost, loss, {pose0, sb0, pose1, sb1}, {0, 1});  // drop pose0, sb0
//   ... every factor touching a dropped block (including the previous MarginalizationFactor) ...
//   info->marginalize();                       // evaluates at the CURRENT block values
//   std::vector<double*> kept = info->keptBlocks();   // order of first appearance
//   // after shifting the window, map each old address to its new one:
//   auto* f = new MarginalizationFactor(info, remapped);   // remapped[k] <-> kept[k]
//   problem.AddResidualBlock(f, nullptr, f->blocks());
//
// Manifolds: a block of ambient size 7 is a pose (PoseManifold), any other size is Euclidean,
// unless setManifold() says otherwise. Tangent-space Jacobians are computed as the ambient
// Jacobian times the manifold's PlusJacobian; robust losses are applied like Ceres' Corrector.
// Pointers given to addResidualBlock (cost, loss) are NOT owned and only need to stay valid
// until marginalize() returns. Parameter values are read at marginalize().
#pragma once

#include <memory>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <ceres/cost_function.h>
#include <ceres/loss_function.h>
#include <ceres/manifold.h>

namespace gf {

class MarginalizationInfo {
 public:
  MarginalizationInfo();

  /// Use manifold m for the block at this address (overrides the size rule).
  void setManifold(const double* block, std::shared_ptr<const ceres::Manifold> m);
  /// Treat this block as constant: it is neither dropped nor kept (conditioned on its value).
  void setConstant(const double* block);
  /// Add a residual block; drop_indices index into blocks (the blocks to marginalize out).
  void addResidualBlock(ceres::CostFunction* cost, ceres::LossFunction* loss, const std::vector<double*>& blocks,
                        const std::vector<int>& drop_indices);
  /// Evaluate all residual blocks, build H and g, Schur-complement the dropped blocks (pseudo-
  /// inverse, eigenvalues <= 1e-8 discarded) and store the prior. Throws std::runtime_error if
  /// a cost function fails to evaluate or nothing is kept.
  void marginalize();
  bool ready() const { return ready_; }

  // The prior: r(x) = r0 + J (x [-] x0), x over the kept blocks (tangent coordinates).
  std::vector<double*> keptBlocks() const;
  const std::vector<int>& keptAmbientSizes() const { return kept_ambient_; }
  const std::vector<int>& keptTangentSizes() const { return kept_tangent_; }
  const std::vector<std::shared_ptr<const ceres::Manifold>>& keptManifolds() const { return kept_manifolds_; }
  const std::vector<Eigen::VectorXd>& keptX0() const { return kept_x0_; }  // ambient values
  const Eigen::MatrixXd& linearizedJacobian() const { return J0_; }        // n x n (tangent)
  const Eigen::VectorXd& linearizedResidual() const { return r0_; }        // n
  int keptTangentDim() const { return static_cast<int>(r0_.size()); }
  int droppedTangentDim() const { return m_; }
  /// Move kept block k's linearization point to `x0` (ambient) and re-express its Jacobian
  /// columns in the new tangent coordinates: J0.cols(k) <- J0.cols(k) * A, A (tangent x
  /// tangent) mapping new to old offsets (dx_old = A dx_new). Used when the states are moved
  /// rigidly (gauge hold): moving x0 the same way keeps r(x) unchanged. Throws on bad sizes.
  void moveKeptBlock(std::size_t k, const Eigen::VectorXd& x0, const Eigen::MatrixXd& A);

 private:
  struct ResidualBlock {
    ceres::CostFunction* cost;
    ceres::LossFunction* loss;
    std::vector<double*> blocks;
  };
  struct BlockInfo {
    int ambient = 0, tangent = 0, index = -1;  // index: tangent offset in H
    bool drop = false;
    std::shared_ptr<const ceres::Manifold> manifold;
  };
  void registerBlock(double* block, int ambient_size, bool drop);
  void assignIndices(std::vector<double*>* order);
  void accumulate(const ResidualBlock& rb, Eigen::MatrixXd* H, Eigen::VectorXd* g) const;
  void schurAndFactor(const Eigen::MatrixXd& H, const Eigen::VectorXd& g);

  std::shared_ptr<const ceres::Manifold> pose_manifold_;
  std::unordered_map<const double*, std::shared_ptr<const ceres::Manifold>> manifold_override_;
  std::unordered_map<const double*, bool> constant_;
  std::unordered_map<const double*, BlockInfo> blocks_;
  std::vector<double*> first_seen_;  // every block in order of first appearance
  std::vector<ResidualBlock> residuals_;
  int m_ = 0, n_ = 0;                // dropped / kept tangent dimensions
  std::vector<double*> kept_;
  std::vector<int> kept_ambient_, kept_tangent_;
  std::vector<std::shared_ptr<const ceres::Manifold>> kept_manifolds_;
  std::vector<Eigen::VectorXd> kept_x0_;
  Eigen::MatrixXd J0_;
  Eigen::VectorXd r0_;
  bool ready_ = false;
};

/// Linear prior from a MarginalizationInfo: r = r0 + J0 (x [-] x0) over the kept blocks.
/// The ambient Jacobian returned is J0 * D(x) * MinusJacobian(x), where D(x) is the derivative
/// of (x [-] x0) w.r.t. the tangent at x (central differences through the manifold, = I at
/// x = x0); Ceres' PlusJacobian(x) then gives exactly J0 * D(x) in the tangent space.
class MarginalizationFactor : public ceres::CostFunction {
 public:
  /// blocks: the current addresses of the kept blocks, same order as info->keptBlocks().
  MarginalizationFactor(std::shared_ptr<const MarginalizationInfo> info, std::vector<double*> blocks);
  /// Same addresses as at marginalization time.
  explicit MarginalizationFactor(const std::shared_ptr<const MarginalizationInfo>& info);

  const std::vector<double*>& blocks() const { return blocks_; }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  Eigen::MatrixXd chartDerivative(int k, const double* x) const;
  std::shared_ptr<const MarginalizationInfo> info_;
  std::vector<double*> blocks_;
};

}  // namespace gf
