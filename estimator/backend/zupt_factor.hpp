// Zero-velocity update (ZUPT) factors, added while the motion classifier says the robot stands
// still (autodiff):
//   ZeroVelocityFactor over (speed_bias 9): residual (3) = v_w / sigma_v          (v in m/s)
//   StillPoseFactor over (pose_i 7, pose_j 7) = IMU poses [p, q(x y z w)]:
//     residual (6) = [ R_i^T (p_j - p_i) / sigma_p ,  2 vec(q_i^-1 q_j) / sigma_q ]
//   i.e. the relative pose between two consecutive stationary frames is the identity.
#pragma once

#include <ceres/autodiff_cost_function.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gf {

struct ZeroVelocityFactor {
  explicit ZeroVelocityFactor(double sigma_v) : inv_(1.0 / sigma_v) {}
  template <typename T>
  bool operator()(const T* sb, T* r) const {
    for (int k = 0; k < 3; ++k) r[k] = sb[k] * T(inv_);
    return true;
  }
  static ceres::CostFunction* create(double sigma_v) {
    return new ceres::AutoDiffCostFunction<ZeroVelocityFactor, 3, 9>(new ZeroVelocityFactor(sigma_v));
  }

 private:
  double inv_;  // 1 / (m/s)
};

struct StillPoseFactor {
  StillPoseFactor(double sigma_p, double sigma_q) : ip_(1.0 / sigma_p), iq_(1.0 / sigma_q) {}
  template <typename T>
  bool operator()(const T* pi, const T* pj, T* r) const {
    const Eigen::Matrix<T, 3, 1> p_i(pi[0], pi[1], pi[2]), p_j(pj[0], pj[1], pj[2]);
    const Eigen::Quaternion<T> q_i(pi[6], pi[3], pi[4], pi[5]), q_j(pj[6], pj[3], pj[4], pj[5]);
    const Eigen::Matrix<T, 3, 1> dp = q_i.conjugate() * (p_j - p_i);
    Eigen::Quaternion<T> dq = q_i.conjugate() * q_j;
    if (dq.w() < T(0)) dq.coeffs() = -dq.coeffs();
    for (int k = 0; k < 3; ++k) {
      r[k] = dp[k] * T(ip_);
      r[3 + k] = T(2) * dq.vec()[k] * T(iq_);
    }
    return true;
  }
  static ceres::CostFunction* create(double sigma_p, double sigma_q) {
    return new ceres::AutoDiffCostFunction<StillPoseFactor, 6, 7, 7>(new StillPoseFactor(sigma_p, sigma_q));
  }

 private:
  double ip_, iq_;  // 1/m, 1/rad
};

}  // namespace gf
