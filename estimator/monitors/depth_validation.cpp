#include "estimator/monitors/depth_validation.hpp"

#include <cmath>

namespace gf {

double triangulateAnchorDepth(const Landmark& l, std::size_t k, const CameraPoses& T_w_c,
                              double* angle_deg) {
  auto ia = T_w_c.find(l.anchor()), ik = T_w_c.find(l.obs[k].frame);
  if (ia == T_w_c.end() || ik == T_w_c.end()) return -1;
  const Pose T_k_a = ik->second.inverse() * ia->second;  // anchor camera in camera k
  const Eigen::Vector3d r = T_k_a.q * l.obs.front().xy1;  // P_k = d r + t
  const Eigen::Vector3d b = l.obs[k].xy1;
  *angle_deg = std::acos(std::min(1.0, r.normalized().dot(b.normalized()))) * 180.0 / M_PI;
  // b x (d r + t) = 0  ->  least squares in d
  const Eigen::Vector3d br = b.cross(r), bt = b.cross(T_k_a.p);
  const double den = br.squaredNorm();
  return den > 1e-12 ? -br.dot(bt) / den : -1;
}

DepthValidationResult validateDepths(FeatureManager& fm, const CameraPoses& T_w_c,
                                     const DepthValidationOptions& o) {
  DepthValidationResult res;
  for (auto& kv : fm.landmarks()) {
    Landmark& l = kv.second;
    l.depth_fixed = false;
    const double d = l.obs.front().depth_m;
    if (d <= 0) continue;
    if (d < o.min_depth_m || d > o.max_depth_m) {
      ++res.out_of_range;
      continue;
    }
    double best_angle = 0, d_tri = -1;
    for (std::size_t k = 1; k < l.obs.size(); ++k) {
      double a = 0;
      const double dk = triangulateAnchorDepth(l, k, T_w_c, &a);
      if (dk > 0 && a > best_angle) best_angle = a, d_tri = dk;
    }
    if (d_tri <= 0 || best_angle < o.min_parallax_deg) continue;
    const double sigma = o.depth_noise_k * d * d + o.depth_noise_c;
    if (std::abs(d_tri - d) <= o.agree_sigmas * sigma) {
      l.depth_fixed = true;
      l.inv_depth[0] = 1.0 / d;
      ++res.validated;
    } else {
      ++res.disagreed;
    }
  }
  return res;
}

}  // namespace gf
