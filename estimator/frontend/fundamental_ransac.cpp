// Normalised 8-point fundamental matrix (Hartley) inside a fixed-seed RANSAC.
#include "estimator/frontend/fundamental_ransac.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <Eigen/Geometry>
#include <Eigen/SVD>

namespace gf {

namespace {

constexpr int kSample = 8;
constexpr int kMaxIters = 1000;
constexpr std::uint64_t kSeed = 0x5eed'f00d'1234'5678ULL;  // fixed: deterministic per call

using Pts = std::vector<Eigen::Vector2d>;

/// Hartley normalisation: centroid to origin, mean distance sqrt(2).
Eigen::Matrix3d normaliser(const Pts& p, const std::vector<int>& idx) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (int i : idx) c += p[i];
  c /= static_cast<double>(idx.size());
  double d = 0;
  for (int i : idx) d += (p[i] - c).norm();
  d /= static_cast<double>(idx.size());
  const double s = d > 1e-12 ? std::sqrt(2.0) / d : 1.0;
  Eigen::Matrix3d T;
  T << s, 0, -s * c.x(), 0, s, -s * c.y(), 0, 0, 1;
  return T;
}

/// Least-squares F (b^T F a = 0) from the given correspondences (>= 8), rank 2 enforced.
Eigen::Matrix3d eightPoint(const Pts& a, const Pts& b, const std::vector<int>& idx) {
  const Eigen::Matrix3d Ta = normaliser(a, idx), Tb = normaliser(b, idx);
  Eigen::Matrix<double, Eigen::Dynamic, 9> A(static_cast<int>(idx.size()), 9);
  for (int r = 0; r < A.rows(); ++r) {
    const Eigen::Vector3d pa = Ta * a[idx[r]].homogeneous();
    const Eigen::Vector3d pb = Tb * b[idx[r]].homogeneous();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) A(r, 3 * i + j) = pb(i) * pa(j);
  }
  Eigen::JacobiSVD<Eigen::Matrix<double, Eigen::Dynamic, 9>> svd(A, Eigen::ComputeFullV);
  const Eigen::Matrix<double, 9, 1> f = svd.matrixV().col(8);
  Eigen::Matrix3d F;
  F << f(0), f(1), f(2), f(3), f(4), f(5), f(6), f(7), f(8);
  Eigen::JacobiSVD<Eigen::Matrix3d> s2(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Vector3d sv = s2.singularValues();
  sv(2) = 0.0;
  F = s2.matrixU() * sv.asDiagonal() * s2.matrixV().transpose();
  return Tb.transpose() * F * Ta;
}

/// Max of the distances of b to the epipolar line F a and of a to F^T b, px.
double epipolarError(const Eigen::Matrix3d& F, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector3d ha = a.homogeneous(), hb = b.homogeneous();
  const Eigen::Vector3d la = F * ha, lb = F.transpose() * hb;
  const double e = hb.dot(la);
  const double da = la.head<2>().squaredNorm(), db = lb.head<2>().squaredNorm();
  if (da < 1e-30 || db < 1e-30) return 1e30;
  return std::abs(e) / std::sqrt(std::min(da, db));
}

int classify(const Eigen::Matrix3d& F, const Pts& a, const Pts& b, double thr,
             std::vector<unsigned char>& mask) {
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    mask[i] = epipolarError(F, a[i], b[i]) <= thr ? 1 : 0;
    n += mask[i];
  }
  return n;
}

int requiredIters(double inlier_ratio, double confidence) {
  const double w8 = std::pow(inlier_ratio, kSample);
  if (w8 >= 1.0 - 1e-12) return 1;
  if (w8 <= 1e-12) return kMaxIters;
  const double n = std::log(1.0 - confidence) / std::log(1.0 - w8);
  return static_cast<int>(std::min<double>(kMaxIters, std::ceil(n)));
}

}  // namespace

std::vector<unsigned char> fundamentalInliers(const std::vector<Eigen::Vector3d>& a3,
                                              const std::vector<Eigen::Vector3d>& b3,
                                              const FundamentalRansacOptions& opt) {
  const std::size_t n = std::min(a3.size(), b3.size());
  std::vector<unsigned char> best(n, 1);
  if (n < static_cast<std::size_t>(kSample)) return best;
  Pts a(n), b(n);  // virtual-camera pixels
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = opt.focal_px * a3[i].head<2>() / a3[i].z();
    b[i] = opt.focal_px * b3[i].head<2>() / b3[i].z();
  }
  std::mt19937_64 rng(kSeed);
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  std::vector<unsigned char> mask(n);
  int best_n = -1, iters = kMaxIters;
  for (int it = 0; it < iters; ++it) {
    for (int k = 0; k < kSample; ++k) {  // partial Fisher-Yates: all[0..7] is the sample
      std::uniform_int_distribution<std::size_t> pick(k, n - 1);
      std::swap(all[k], all[pick(rng)]);
    }
    const std::vector<int> sample(all.begin(), all.begin() + kSample);
    const int cnt = classify(eightPoint(a, b, sample), a, b, opt.thresh_px, mask);
    if (cnt > best_n) {
      best_n = cnt;
      best = mask;
      iters = std::min(iters, requiredIters(double(cnt) / double(n), opt.confidence));
    }
  }
  // Refit on all inliers; accept the refit when it keeps at least as many.
  std::vector<int> in;
  for (std::size_t i = 0; i < n; ++i)
    if (best[i]) in.push_back(static_cast<int>(i));
  if (in.size() >= static_cast<std::size_t>(kSample)) {
    if (classify(eightPoint(a, b, in), a, b, opt.thresh_px, mask) >= best_n) best = mask;
  }
  return best;
}

}  // namespace gf
