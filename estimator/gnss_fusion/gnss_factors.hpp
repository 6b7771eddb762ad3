// Ceres factors of the tightly-coupled GNSS fusion (autodiff; Jacobians checked numerically in
// tests/estimator/gnss_fusion/). Frames and blocks:
//   local world w (the estimator's, z up)  --yaw about z, then anchor-->  ENU frame at the fixed
//   reference point ref_ecef (the coarse anchor of the global initialization):
//     p_enu = Rz(yaw) * p_w + anchor,   p_ecef = ref_ecef + R_ecef_enu * p_enu.
//   anchor block: double[3], origin of w in that ENU frame, m.   yaw block: double[1], rad.
//   clock block:  double[1] per constellation per frame, c * receiver clock bias, m.
//   drift block:  double[1] per frame, c * receiver clock drift, m/s.
// An epoch at time t between window frames i and j uses linear interpolation with
// u = (t - t_i) / (t_j - t_i) of the antenna positions, velocities and clocks of i and j.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <ceres/autodiff_cost_function.h>

#include "estimator/factors/pose_manifold.hpp"

namespace gf::gnss_fusion {

/// The fixed ENU reference of the factors.
struct EnuReference {
  Eigen::Vector3d ref_ecef = Eigen::Vector3d::Zero();     // m
  Eigen::Matrix3d R_ecef_enu = Eigen::Matrix3d::Identity();
};

template <typename T>
Eigen::Matrix<T, 3, 1> rotZ(const T& yaw, const Eigen::Matrix<T, 3, 1>& v) {
  using std::cos;
  using std::sin;
  const T c = cos(yaw), s = sin(yaw);
  return Eigen::Matrix<T, 3, 1>(c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z());
}

/// One pseudorange. Constants: satellite position at transmission in the ECEF frame of
/// reception (Earth rotation applied), the sum of the model terms that do not depend on the
/// receiver (-c*dts + iono + tropo), the antenna lever arm in the IMU frame.
struct PseudorangeFactor {
  PseudorangeFactor(double pr_m, const Eigen::Vector3d& sat_ecef, double corr_m, double sigma_m,
                    double u, const Eigen::Vector3d& lever_i, const EnuReference& ref)
      : pr_(pr_m), sat_(sat_ecef), corr_(corr_m), inv_sigma_(1.0 / sigma_m), u_(u),
        lever_(lever_i), ref_(ref) {}

  template <typename T>
  bool operator()(const T* pose_i, const T* pose_j, const T* clk_i, const T* clk_j,
                  const T* anchor, const T* yaw, T* r) const {
    const PoseView<T> Pi(pose_i), Pj(pose_j);
    const Eigen::Matrix<T, 3, 1> a = lever_.cast<T>();
    const Eigen::Matrix<T, 3, 1> pa = (T(1) - T(u_)) * (Pi.p + Pi.q * a) + T(u_) * (Pj.p + Pj.q * a);
    const Eigen::Matrix<T, 3, 1> enu = rotZ(yaw[0], pa) + Eigen::Map<const Eigen::Matrix<T, 3, 1>>(anchor);
    const Eigen::Matrix<T, 3, 1> rx = ref_.ref_ecef.cast<T>() + ref_.R_ecef_enu.cast<T>() * enu;
    const T clk = (T(1) - T(u_)) * clk_i[0] + T(u_) * clk_j[0];
    const T range = (sat_.cast<T>() - rx).norm();
    r[0] = (T(pr_) - range - T(corr_) - clk) * T(inv_sigma_);
    return true;
  }
  static ceres::CostFunction* create(const PseudorangeFactor& f) {
    return new ceres::AutoDiffCostFunction<PseudorangeFactor, 1, kPoseSize, kPoseSize, 1, 1, 3, 1>(
        new PseudorangeFactor(f));
  }

  double pr_;
  Eigen::Vector3d sat_;
  double corr_, inv_sigma_, u_;
  Eigen::Vector3d lever_;
  EnuReference ref_;
};

/// One Doppler as a range rate (observed = -wavelength * doppler_hz, m/s). Constants: unit
/// line of sight receiver -> satellite (ECEF, from the current estimate), satellite velocity
/// (ECEF of reception), c * satellite clock drift (m/s).
struct DopplerFactor {
  DopplerFactor(double rr_mps, const Eigen::Vector3d& los, const Eigen::Vector3d& sat_vel,
                double sat_drift_mps, double sigma_mps, double u, const EnuReference& ref)
      : rr_(rr_mps), los_(los), vs_(sat_vel), sdrift_(sat_drift_mps), inv_sigma_(1.0 / sigma_mps),
        u_(u), ref_(ref) {}

  template <typename T>
  bool operator()(const T* sb_i, const T* sb_j, const T* drift_i, const T* drift_j, const T* yaw,
                  T* r) const {
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> vi(sb_i), vj(sb_j);
    const Eigen::Matrix<T, 3, 1> v_w = (T(1) - T(u_)) * vi + T(u_) * vj;
    const Eigen::Matrix<T, 3, 1> v_ecef = ref_.R_ecef_enu.cast<T>() * rotZ(yaw[0], v_w);
    const T drift = (T(1) - T(u_)) * drift_i[0] + T(u_) * drift_j[0];
    const T model = los_.cast<T>().dot(vs_.cast<T>() - v_ecef) + drift - T(sdrift_);
    r[0] = (T(rr_) - model) * T(inv_sigma_);
    return true;
  }
  static ceres::CostFunction* create(const DopplerFactor& f) {
    return new ceres::AutoDiffCostFunction<DopplerFactor, 1, kSpeedBiasSize, kSpeedBiasSize, 1, 1, 1>(
        new DopplerFactor(f));
  }

  double rr_;
  Eigen::Vector3d los_, vs_;
  double sdrift_, inv_sigma_, u_;
  EnuReference ref_;
};

/// Variance (m^2) that a two-state receiver clock's bias gains over dt_s seconds: white frequency
/// noise bias_rw (m/sqrt(s)) and random-walk frequency noise drift_rw (m/s/sqrt(s)).
inline double clockBiasVariance(double dt_s, double bias_rw, double drift_rw) {
  return bias_rw * bias_rw * dt_s + drift_rw * drift_rw * dt_s * dt_s * dt_s / 3.0;
}

/// Clock bias-drift consistency between frames i and j (dt apart): b_j - b_i = (d_i + d_j)/2 dt.
struct ClockBiasDriftFactor {
  ClockBiasDriftFactor(double dt_s, double sigma_m) : dt_(dt_s), inv_sigma_(1.0 / sigma_m) {}
  template <typename T>
  bool operator()(const T* b_i, const T* b_j, const T* d_i, const T* d_j, T* r) const {
    r[0] = (b_j[0] - b_i[0] - T(0.5 * dt_) * (d_i[0] + d_j[0])) * T(inv_sigma_);
    return true;
  }
  static ceres::CostFunction* create(double dt_s, double rw_m_per_sqrt_s) {
    const double sigma = rw_m_per_sqrt_s * std::sqrt(std::max(dt_s, 1e-3));
    return new ceres::AutoDiffCostFunction<ClockBiasDriftFactor, 1, 1, 1, 1, 1>(
        new ClockBiasDriftFactor(dt_s, sigma));
  }
  double dt_, inv_sigma_;
};

/// Drift smoothness (random walk): d_j - d_i = 0 with std rw * sqrt(dt).
struct DriftSmoothFactor {
  explicit DriftSmoothFactor(double sigma) : inv_sigma_(1.0 / sigma) {}
  template <typename T>
  bool operator()(const T* d_i, const T* d_j, T* r) const {
    r[0] = (d_j[0] - d_i[0]) * T(inv_sigma_);
    return true;
  }
  static ceres::CostFunction* create(double dt_s, double rw_mps_per_sqrt_s) {
    return new ceres::AutoDiffCostFunction<DriftSmoothFactor, 1, 1, 1>(
        new DriftSmoothFactor(rw_mps_per_sqrt_s * std::sqrt(std::max(dt_s, 1e-3))));
  }
  double inv_sigma_;
};

/// Prior on the anchor (m) and yaw (rad) at their previous estimate.
struct AnchorYawPrior {
  AnchorYawPrior(const Eigen::Vector3d& a0, double yaw0, double sigma_a, double sigma_yaw)
      : a0_(a0), yaw0_(yaw0), inv_a_(1.0 / sigma_a), inv_y_(1.0 / sigma_yaw) {}
  template <typename T>
  bool operator()(const T* anchor, const T* yaw, T* r) const {
    using std::atan2;
    using std::cos;
    using std::sin;
    for (int k = 0; k < 3; ++k) r[k] = (anchor[k] - T(a0_[k])) * T(inv_a_);
    const T d = yaw[0] - T(yaw0_);
    r[3] = atan2(sin(d), cos(d)) * T(inv_y_);
    return true;
  }
  static ceres::CostFunction* create(const Eigen::Vector3d& a0, double yaw0, double sa, double sy) {
    return new ceres::AutoDiffCostFunction<AnchorYawPrior, 4, 3, 1>(new AnchorYawPrior(a0, yaw0, sa, sy));
  }
  Eigen::Vector3d a0_;
  double yaw0_, inv_a_, inv_y_;
};

/// Prior on a window frame's position (m) and yaw (heading of the body x axis, rad): the
/// AnchorYawPrior residual on the frame's pose. When the window factors start (and while the
/// anchor is not in the marginalization prior), the window's absolute position and yaw have no
/// other prior than the gauge the estimator held until then.
struct FramePositionYawPrior {
  FramePositionYawPrior(const Eigen::Vector3d& p0, double yaw0, double sigma_p, double sigma_yaw)
      : prior_(p0, yaw0, sigma_p, sigma_yaw) {}
  template <typename T>
  bool operator()(const T* pose, T* r) const {
    using std::atan2;
    const PoseView<T> P(pose);
    const Eigen::Matrix<T, 3, 1> x = P.q * Eigen::Matrix<T, 3, 1>(T(1), T(0), T(0));
    const T yaw = atan2(x.y(), x.x());
    return prior_(P.p.data(), &yaw, r);
  }
  static ceres::CostFunction* create(const Eigen::Vector3d& p0, double yaw0, double sp, double sy) {
    return new ceres::AutoDiffCostFunction<FramePositionYawPrior, 4, kPoseSize>(
        new FramePositionYawPrior(p0, yaw0, sp, sy));
  }
  AnchorYawPrior prior_;
};

}  // namespace gf::gnss_fusion

namespace gf::gnss_fusion {

/// Weak prior x = x0 (std sigma) on a scalar block: keeps clock/drift blocks that only few
/// measurements touch well-posed.
struct ScalarPrior {
  ScalarPrior(double x0, double sigma) : x0_(x0), inv_sigma_(1.0 / sigma) {}
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = (x[0] - T(x0_)) * T(inv_sigma_);
    return true;
  }
  static ceres::CostFunction* create(double x0, double sigma) {
    return new ceres::AutoDiffCostFunction<ScalarPrior, 1, 1>(new ScalarPrior(x0, sigma));
  }
  double x0_, inv_sigma_;
};

}  // namespace gf::gnss_fusion
