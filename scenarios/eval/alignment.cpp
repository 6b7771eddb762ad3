#include "scenarios/eval/alignment.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <Eigen/SVD>

#include "estimator/io/strict_yaml.hpp"

namespace gf::eval {
namespace {

Eigen::Vector3d centroid(const std::vector<Eigen::Vector3d>& x) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : x) c += p;
  return c / static_cast<double>(x.size());
}

void checkSizes(const std::vector<Eigen::Vector3d>& est, const std::vector<Eigen::Vector3d>& gt) {
  if (est.size() != gt.size() || est.size() < 3)
    throw InputError("alignment needs at least 3 matched position pairs, got " +
                     std::to_string(std::min(est.size(), gt.size())));
}

}  // namespace

AlignMode parseAlignMode(const std::string& name) {
  std::string n = name;
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
  if (n == "se3") return AlignMode::SE3;
  if (n == "sim3") return AlignMode::SIM3;
  if (n == "posyaw") return AlignMode::POSYAW;
  if (n == "none") return AlignMode::NONE;
  throw InputError("alignment mode '" + name + "': expected se3, sim3, posyaw or none");
}

std::string toString(AlignMode mode) {
  switch (mode) {
    case AlignMode::SE3: return "se3";
    case AlignMode::SIM3: return "sim3";
    case AlignMode::POSYAW: return "posyaw";
    case AlignMode::NONE: return "none";
  }
  return "?";
}

Pose Sim3::apply(const Pose& T_est) const {
  return Pose(Eigen::Quaterniond(R) * T_est.q, apply(T_est.p));
}

Sim3 umeyama(const std::vector<Eigen::Vector3d>& est, const std::vector<Eigen::Vector3d>& gt,
             bool with_scale) {
  checkSizes(est, gt);
  const double n = static_cast<double>(est.size());
  const Eigen::Vector3d mu_e = centroid(est), mu_g = centroid(gt);
  // Cross-covariance Σ = 1/n Σ (g − μg)(e − μe)ᵀ and the estimate's variance σe².
  Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();
  double var_e = 0.0;
  for (std::size_t i = 0; i < est.size(); ++i) {
    const Eigen::Vector3d de = est[i] - mu_e;
    sigma += (gt[i] - mu_g) * de.transpose();
    var_e += de.squaredNorm();
  }
  sigma /= n;
  var_e /= n;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sigma, Eigen::ComputeFullU | Eigen::ComputeFullV);
  // S flips the weakest axis when U Vᵀ would be a reflection.
  Eigen::Vector3d S(1.0, 1.0, 1.0);
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) S(2) = -1.0;
  Sim3 out;
  out.R = svd.matrixU() * S.asDiagonal() * svd.matrixV().transpose();
  if (with_scale) {
    if (var_e < 1e-18)
      throw InputError("sim3 alignment: the estimate does not move (position spread " +
                       std::to_string(std::sqrt(var_e)) + " m), its scale is undefined");
    out.s = svd.singularValues().dot(S) / var_e;
  }
  out.t = mu_g - out.s * (out.R * mu_e);
  return out;
}

Sim3 alignPosYaw(const std::vector<Eigen::Vector3d>& est, const std::vector<Eigen::Vector3d>& gt) {
  checkSizes(est, gt);
  const Eigen::Vector3d mu_e = centroid(est), mu_g = centroid(gt);
  // Minimise Σ ‖g̃ − Rz(θ) ẽ‖²: only the xy part depends on θ, giving
  // θ = atan2(Σ ẽx g̃y − ẽy g̃x, Σ ẽx g̃x + ẽy g̃y).
  double sin_sum = 0.0, cos_sum = 0.0;
  for (std::size_t i = 0; i < est.size(); ++i) {
    const Eigen::Vector3d e = est[i] - mu_e, g = gt[i] - mu_g;
    sin_sum += e.x() * g.y() - e.y() * g.x();
    cos_sum += e.x() * g.x() + e.y() * g.y();
  }
  Sim3 out;
  out.R = Eigen::AngleAxisd(std::atan2(sin_sum, cos_sum), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  out.t = mu_g - out.R * mu_e;
  return out;
}

Eigen::Matrix3d positionCovariance(const std::vector<Eigen::Vector3d>& x) {
  if (x.empty()) return Eigen::Matrix3d::Zero();
  const Eigen::Vector3d mu = centroid(x);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : x) cov += (p - mu) * (p - mu).transpose();
  return cov / static_cast<double>(x.size());
}

double secondaryExtent(const std::vector<Eigen::Vector3d>& gt) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(positionCovariance(gt));
  return std::sqrt(std::max(0.0, svd.singularValues()(1)));
}

Sim3 alignFromOrientations(const std::vector<Pose>& est, const std::vector<Pose>& gt, bool yaw_only) {
  if (est.size() != gt.size() || est.empty())
    throw InputError("orientation alignment needs matched pose pairs, got " + std::to_string(est.size()) +
                     " and " + std::to_string(gt.size()));
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  Eigen::Vector3d mu_e = Eigen::Vector3d::Zero(), mu_g = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < est.size(); ++i) {
    sum += (gt[i].q * est[i].q.conjugate()).toRotationMatrix();
    mu_e += est[i].p;
    mu_g += gt[i].p;
  }
  mu_e /= double(est.size());
  mu_g /= double(est.size());
  Sim3 out;
  if (yaw_only) {  // argmax_θ tr(Rz(θ)ᵀ Σ): θ = atan2(Σ10 − Σ01, Σ00 + Σ11)
    out.R = Eigen::AngleAxisd(std::atan2(sum(1, 0) - sum(0, 1), sum(0, 0) + sum(1, 1)),
                              Eigen::Vector3d::UnitZ()).toRotationMatrix();
  } else {  // projection of the sum onto SO(3)
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Vector3d S(1.0, 1.0, 1.0);
    if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) S(2) = -1.0;
    out.R = svd.matrixU() * S.asDiagonal() * svd.matrixV().transpose();
  }
  out.t = mu_g - out.R * mu_e;
  return out;
}

Sim3 align(const std::vector<Eigen::Vector3d>& est, const std::vector<Eigen::Vector3d>& gt,
           AlignMode mode) {
  switch (mode) {
    case AlignMode::SE3: return umeyama(est, gt, false);
    case AlignMode::SIM3: return umeyama(est, gt, true);
    case AlignMode::POSYAW: return alignPosYaw(est, gt);
    case AlignMode::NONE: break;
  }
  return Sim3{};
}

}  // namespace gf::eval
