// Marginalization: tangent-space linearisation of the residual blocks touching the dropped
// states, Schur complement, and the linear prior factor that replaces them.
#include "estimator/factors/marginalization.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "estimator/factors/pose_manifold.hpp"

namespace gf {
namespace {

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr double kEigEps = 1e-8;  // eigenvalue threshold of the pseudo-inverses

/// Robust-loss correction of one residual block (same maths as Ceres' Corrector): rescales r
/// and the Jacobians so that 0.5 |r'|^2 has the loss's gradient and Gauss-Newton Hessian.
void applyLoss(const ceres::LossFunction* loss, Eigen::VectorXd* r, std::vector<Eigen::MatrixXd>* J) {
  if (loss == nullptr) return;
  const double sq = r->squaredNorm();
  double rho[3];
  loss->Evaluate(sq, rho);
  const double sqrt_rho1 = std::sqrt(std::max(rho[1], 0.0));
  double scale = sqrt_rho1, alpha_sq = 0.0;
  if (sq > 0.0 && rho[2] > 0.0) {
    const double alpha = 1.0 - std::sqrt(1.0 + 2.0 * sq * rho[2] / rho[1]);
    scale = sqrt_rho1 / (1.0 - alpha);
    alpha_sq = alpha / sq;
  }
  for (Eigen::MatrixXd& j : *J) j = sqrt_rho1 * (j - alpha_sq * (*r) * (r->transpose() * j));
  *r *= scale;
}

}  // namespace

MarginalizationInfo::MarginalizationInfo() : pose_manifold_(std::make_shared<PoseManifold>()) {}

void MarginalizationInfo::setManifold(const double* block, std::shared_ptr<const ceres::Manifold> m) {
  manifold_override_[block] = std::move(m);
}

void MarginalizationInfo::setConstant(const double* block) { constant_[block] = true; }

void MarginalizationInfo::registerBlock(double* block, int ambient_size, bool drop) {
  auto it = blocks_.find(block);
  if (it == blocks_.end()) {
    BlockInfo b;
    b.ambient = ambient_size;
    const auto ov = manifold_override_.find(block);
    if (ov != manifold_override_.end()) b.manifold = ov->second;
    else if (ambient_size == kPoseSize) b.manifold = pose_manifold_;
    b.tangent = b.manifold ? b.manifold->TangentSize() : ambient_size;
    if (b.manifold && b.manifold->AmbientSize() != ambient_size) {
      throw std::invalid_argument("MarginalizationInfo: manifold size does not match the block");
    }
    it = blocks_.emplace(block, b).first;
    first_seen_.push_back(block);
  } else if (it->second.ambient != ambient_size) {
    throw std::invalid_argument("MarginalizationInfo: block used with two different sizes");
  }
  it->second.drop = it->second.drop || drop;
}

void MarginalizationInfo::addResidualBlock(ceres::CostFunction* cost, ceres::LossFunction* loss,
                                           const std::vector<double*>& blocks, const std::vector<int>& drop_indices) {
  const std::vector<int32_t>& sizes = cost->parameter_block_sizes();
  if (sizes.size() != blocks.size()) throw std::invalid_argument("MarginalizationInfo: wrong number of blocks");
  std::vector<bool> drop(blocks.size(), false);
  for (int d : drop_indices) {
    if (d < 0 || d >= static_cast<int>(blocks.size())) throw std::invalid_argument("MarginalizationInfo: bad drop index");
    drop[d] = true;
  }
  for (size_t k = 0; k < blocks.size(); ++k) registerBlock(blocks[k], sizes[k], drop[k]);
  residuals_.push_back({cost, loss, blocks});
  ready_ = false;
}

// Dropped blocks first (tangent offsets 0..m), kept blocks after (m..m+n), constants none.
void MarginalizationInfo::assignIndices(std::vector<double*>* kept) {
  m_ = n_ = 0;
  kept->clear();
  for (double* b : first_seen_) {
    BlockInfo& bi = blocks_[b];
    bi.index = -1;
    if (constant_.count(b) || !bi.drop) continue;
    bi.index = m_;
    m_ += bi.tangent;
  }
  for (double* b : first_seen_) {
    BlockInfo& bi = blocks_[b];
    if (constant_.count(b) || bi.drop) continue;
    bi.index = m_ + n_;
    n_ += bi.tangent;
    kept->push_back(b);
  }
}

// Evaluate one residual block, move its Jacobians to the tangent spaces, apply the loss and
// add J^T J and J^T r into H and g.
void MarginalizationInfo::accumulate(const ResidualBlock& rb, Eigen::MatrixXd* H, Eigen::VectorXd* g) const {
  const int nr = rb.cost->num_residuals();
  const std::vector<int32_t>& sizes = rb.cost->parameter_block_sizes();
  std::vector<RowMat> Ja(sizes.size());
  std::vector<double*> jac_ptrs(sizes.size());
  for (size_t k = 0; k < sizes.size(); ++k) {
    Ja[k].resize(nr, sizes[k]);
    jac_ptrs[k] = Ja[k].data();
  }
  Eigen::VectorXd r(nr);
  if (!rb.cost->Evaluate(rb.blocks.data(), r.data(), jac_ptrs.data())) {
    throw std::runtime_error("MarginalizationInfo: a cost function failed to evaluate");
  }
  std::vector<Eigen::MatrixXd> Jt(sizes.size());
  for (size_t k = 0; k < sizes.size(); ++k) {
    const BlockInfo& bi = blocks_.at(rb.blocks[k]);
    if (!bi.manifold) {
      Jt[k] = Ja[k];
      continue;
    }
    RowMat P(bi.ambient, bi.tangent);
    bi.manifold->PlusJacobian(rb.blocks[k], P.data());
    Jt[k] = Ja[k] * P;
  }
  applyLoss(rb.loss, &r, &Jt);
  for (size_t a = 0; a < sizes.size(); ++a) {
    const BlockInfo& ba = blocks_.at(rb.blocks[a]);
    if (ba.index < 0) continue;
    g->segment(ba.index, ba.tangent) += Jt[a].transpose() * r;
    for (size_t b = 0; b < sizes.size(); ++b) {
      const BlockInfo& bb = blocks_.at(rb.blocks[b]);
      if (bb.index < 0) continue;
      H->block(ba.index, bb.index, ba.tangent, bb.tangent) += Jt[a].transpose() * Jt[b];
    }
  }
}

// Schur complement of the dropped part, then factor the prior as 0.5 |r0 + J0 dx|^2.
void MarginalizationInfo::schurAndFactor(const Eigen::MatrixXd& H, const Eigen::VectorXd& g) {
  Eigen::MatrixXd Hs = H.bottomRightCorner(n_, n_);
  Eigen::VectorXd gs = g.tail(n_);
  if (m_ > 0) {
    const Eigen::MatrixXd Hmm = 0.5 * (H.topLeftCorner(m_, m_) + H.topLeftCorner(m_, m_).transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Hmm);
    const Eigen::VectorXd& ev = es.eigenvalues();
    const Eigen::VectorXd inv = (ev.array() > kEigEps).select(ev.array().inverse(), 0.0);
    const Eigen::MatrixXd Hmm_inv = es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
    const Eigen::MatrixXd Hrm = H.bottomLeftCorner(n_, m_);
    Hs -= Hrm * Hmm_inv * Hrm.transpose();
    gs -= Hrm * Hmm_inv * g.head(m_);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (Hs + Hs.transpose()));
  const Eigen::VectorXd& ev = es.eigenvalues();
  const Eigen::VectorXd s = (ev.array() > kEigEps).select(ev.array().sqrt(), 0.0);
  const Eigen::VectorXd s_inv = (ev.array() > kEigEps).select(ev.array().sqrt().inverse(), 0.0);
  J0_ = s.asDiagonal() * es.eigenvectors().transpose();
  r0_ = s_inv.asDiagonal() * es.eigenvectors().transpose() * gs;
}

void MarginalizationInfo::marginalize() {
  assignIndices(&kept_);
  if (n_ == 0) throw std::runtime_error("MarginalizationInfo: no block is kept");
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m_ + n_, m_ + n_);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m_ + n_);
  for (const ResidualBlock& rb : residuals_) accumulate(rb, &H, &g);
  schurAndFactor(H, g);
  kept_ambient_.clear();
  kept_tangent_.clear();
  kept_manifolds_.clear();
  kept_x0_.clear();
  for (double* b : kept_) {
    const BlockInfo& bi = blocks_.at(b);
    kept_ambient_.push_back(bi.ambient);
    kept_tangent_.push_back(bi.tangent);
    kept_manifolds_.push_back(bi.manifold);
    kept_x0_.push_back(Eigen::Map<const Eigen::VectorXd>(b, bi.ambient));
  }
  ready_ = true;
}

std::vector<double*> MarginalizationInfo::keptBlocks() const { return kept_; }

void MarginalizationInfo::moveKeptBlock(std::size_t k, const Eigen::VectorXd& x0, const Eigen::MatrixXd& A) {
  if (!ready_ || k >= kept_.size()) throw std::invalid_argument("MarginalizationInfo: no kept block k");
  const int nt = kept_tangent_[k];
  if (x0.size() != kept_ambient_[k] || A.rows() != nt || A.cols() != nt)
    throw std::invalid_argument("MarginalizationInfo: moveKeptBlock sizes do not match the block");
  int off = 0;
  for (std::size_t i = 0; i < k; ++i) off += kept_tangent_[i];
  J0_.middleCols(off, nt) = (J0_.middleCols(off, nt) * A).eval();
  kept_x0_[k] = x0;
}

}  // namespace gf

// ---------------------------------------------------------------------------------------------
namespace gf {

MarginalizationFactor::MarginalizationFactor(std::shared_ptr<const MarginalizationInfo> info, std::vector<double*> blocks)
    : info_(std::move(info)), blocks_(std::move(blocks)) {
  if (!info_ || !info_->ready()) throw std::invalid_argument("MarginalizationFactor: info not marginalized");
  if (blocks_.size() != info_->keptAmbientSizes().size()) {
    throw std::invalid_argument("MarginalizationFactor: wrong number of block addresses");
  }
  for (int s : info_->keptAmbientSizes()) mutable_parameter_block_sizes()->push_back(s);
  set_num_residuals(info_->keptTangentDim());
}

MarginalizationFactor::MarginalizationFactor(const std::shared_ptr<const MarginalizationInfo>& info)
    : MarginalizationFactor(info, info ? info->keptBlocks() : std::vector<double*>{}) {}

// D(x) = d (Plus(x, e) [-] x0) / d e at e = 0, by central differences through the manifold.
Eigen::MatrixXd MarginalizationFactor::chartDerivative(int k, const double* x) const {
  const ceres::Manifold& M = *info_->keptManifolds()[k];
  const Eigen::VectorXd& x0 = info_->keptX0()[k];
  const int na = M.AmbientSize(), nt = M.TangentSize();
  const double h = 1e-6;
  Eigen::MatrixXd D(nt, nt);
  Eigen::VectorXd xp(na), xm(na), dp(nt), dm(nt);
  for (int i = 0; i < nt; ++i) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(nt, i) * h;
    const Eigen::VectorXd em = -e;
    M.Plus(x, e.data(), xp.data());
    M.Plus(x, em.data(), xm.data());
    M.Minus(xp.data(), x0.data(), dp.data());
    M.Minus(xm.data(), x0.data(), dm.data());
    D.col(i) = (dp - dm) / (2.0 * h);
  }
  return D;
}

bool MarginalizationFactor::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const auto& amb = info_->keptAmbientSizes();
  const auto& tan = info_->keptTangentSizes();
  const auto& mans = info_->keptManifolds();
  const Eigen::MatrixXd& J0 = info_->linearizedJacobian();
  const int n = info_->keptTangentDim();
  Eigen::VectorXd dx(n);
  for (size_t k = 0, off = 0; k < amb.size(); off += tan[k], ++k) {
    const Eigen::VectorXd& x0 = info_->keptX0()[k];
    if (mans[k]) {
      if (!mans[k]->Minus(parameters[k], x0.data(), dx.data() + off)) return false;
    } else {
      dx.segment(off, tan[k]) = Eigen::Map<const Eigen::VectorXd>(parameters[k], amb[k]) - x0;
    }
  }
  Eigen::Map<Eigen::VectorXd>(residuals, n) = info_->linearizedResidual() + J0 * dx;
  if (jacobians == nullptr) return true;
  for (size_t k = 0, off = 0; k < amb.size(); off += tan[k], ++k) {
    if (jacobians[k] == nullptr) continue;
    Eigen::Map<RowMat> Jk(jacobians[k], n, amb[k]);
    if (!mans[k]) {
      Jk = J0.middleCols(off, tan[k]);
      continue;
    }
    RowMat Mj(tan[k], amb[k]);
    if (!mans[k]->MinusJacobian(parameters[k], Mj.data())) return false;
    Jk = J0.middleCols(off, tan[k]) * chartDerivative(static_cast<int>(k), parameters[k]) * Mj;
  }
  return true;
}

}  // namespace gf
