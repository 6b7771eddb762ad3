// IMU preintegration between two keyframes (mid-point rule), with the 15x15 Jacobian of the
// deltas w.r.t. the error state and its covariance, for the IMU factor.
//
// Conventions:
//   - deltas are expressed in the IMU frame at the first keyframe (i):
//       delta_p = R_w_i^T (p_j - p_i - v_i dt - 0.5 g_w dt^2),  delta_v = R_w_i^T (v_j - v_i - g_w dt),
//       delta_q = q_w_i^-1 q_w_j.
//   - gravity g_w is the gravity ACCELERATION in the world, e.g. (0, 0, -9.81); the
//     accelerometer measures acc = R_w_i^T (a_w - g_w) + ba + noise, gyro = w_i + bg + noise.
//   - error state / residual order: [dp (0), dtheta (3), dv (6), dba (9), dbg (12)];
//     dtheta is a RIGHT perturbation: R_true = R_est * Exp(dtheta).
//   - noise: continuous-time densities (Kalibr / VINS config values). Per integration step of
//     dt, the white noise on the (mid-point averaged) acc / gyro has variance n^2/dt and the
//     bias random walk adds w^2 * dt.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gf {

/// Index of each 3-vector in the 15-dim IMU error state / residual.
struct ImuIdx {
  static constexpr int P = 0, R = 3, V = 6, BA = 9, BG = 12;
};

/// IMU noise densities (continuous time).
struct ImuNoise {
  double acc_n = 1.2374e-2;  // accelerometer white noise density, m/s^2/sqrt(Hz)
  double gyr_n = 3.0033e-3;  // gyroscope white noise density, rad/s/sqrt(Hz)
  double acc_w = 1.9218e-4;  // accelerometer bias random walk, m/s^3/sqrt(Hz)
  double gyr_w = 5.4692e-5;  // gyroscope bias random walk, rad/s^2/sqrt(Hz)
};

/// One stored IMU step: duration since the previous sample and the new sample.
struct ImuStep {
  double dt = 0.0;                              // s
  Eigen::Vector3d acc = Eigen::Vector3d::Zero();  // m/s^2, IMU frame
  Eigen::Vector3d gyr = Eigen::Vector3d::Zero();  // rad/s, IMU frame
};

class ImuPreintegration {
 public:
  using Vec15 = Eigen::Matrix<double, 15, 1>;
  using Mat15 = Eigen::Matrix<double, 15, 15>;

  /// acc0/gyr0: the IMU sample at the first keyframe's time; ba/bg: linearisation biases.
  ImuPreintegration(const Eigen::Vector3d& acc0, const Eigen::Vector3d& gyr0, const Eigen::Vector3d& ba,
                    const Eigen::Vector3d& bg, const ImuNoise& n);

  /// Integrate one more sample, dt (s) after the previous one (dt > 0, else throws). Kept for
  /// repropagation.
  void push(double dt, const Eigen::Vector3d& acc, const Eigen::Vector3d& gyr);

  /// Re-integrate every stored sample with new linearisation biases.
  void repropagate(const Eigen::Vector3d& ba, const Eigen::Vector3d& bg);

  // Results (frame i, see header comment).
  const Eigen::Vector3d& deltaP() const { return delta_p_; }     // m
  const Eigen::Quaterniond& deltaQ() const { return delta_q_; }  // q_i_j
  const Eigen::Vector3d& deltaV() const { return delta_v_; }     // m/s
  double sumDt() const { return sum_dt_; }                        // s
  const Mat15& jacobian() const { return jacobian_; }    // d(error state at j)/d(error state at i)
  const Mat15& covariance() const { return covariance_; }
  const Eigen::Vector3d& linearizedBa() const { return lin_ba_; }
  const Eigen::Vector3d& linearizedBg() const { return lin_bg_; }
  const std::vector<ImuStep>& samples() const { return steps_; }
  const ImuNoise& noise() const { return noise_; }

  /// Upper-triangular S with S^T S = covariance^-1 (a tiny diagonal floor keeps it finite).
  Mat15 sqrtInformation() const;

  /// Unwhitened residual [dp, dtheta, dv, dba, dbg] with first-order bias correction.
  Vec15 residual(const Eigen::Vector3d& Pi, const Eigen::Quaterniond& Qi, const Eigen::Vector3d& Vi,
                 const Eigen::Vector3d& Bai, const Eigen::Vector3d& Bgi, const Eigen::Vector3d& Pj,
                 const Eigen::Quaterniond& Qj, const Eigen::Vector3d& Vj, const Eigen::Vector3d& Baj,
                 const Eigen::Vector3d& Bgj, const Eigen::Vector3d& g_w) const {
    return residualT<double>(Pi, Qi, Vi, Bai, Bgi, Pj, Qj, Vj, Baj, Bgj, g_w);
  }

  /// Templated residual (autodiff). Same meaning as residual().
  template <typename T>
  Eigen::Matrix<T, 15, 1> residualT(const Eigen::Matrix<T, 3, 1>& Pi, const Eigen::Quaternion<T>& Qi,
                                    const Eigen::Matrix<T, 3, 1>& Vi, const Eigen::Matrix<T, 3, 1>& Bai,
                                    const Eigen::Matrix<T, 3, 1>& Bgi, const Eigen::Matrix<T, 3, 1>& Pj,
                                    const Eigen::Quaternion<T>& Qj, const Eigen::Matrix<T, 3, 1>& Vj,
                                    const Eigen::Matrix<T, 3, 1>& Baj, const Eigen::Matrix<T, 3, 1>& Bgj,
                                    const Eigen::Vector3d& g_w) const;

 private:
  void reset();
  void integrateStep(double dt, const Eigen::Vector3d& acc1, const Eigen::Vector3d& gyr1);

  ImuNoise noise_;
  Eigen::Vector3d acc0_, gyr0_;      // first sample (m/s^2, rad/s)
  Eigen::Vector3d acc_prev_, gyr_prev_;
  Eigen::Vector3d lin_ba_, lin_bg_;  // linearisation biases
  Eigen::Vector3d delta_p_, delta_v_;
  Eigen::Quaterniond delta_q_;
  double sum_dt_ = 0.0;
  Mat15 jacobian_, covariance_;
  std::vector<ImuStep> steps_;
};

// ---------------------------------------------------------------------------------------------
template <typename T>
Eigen::Matrix<T, 15, 1> ImuPreintegration::residualT(
    const Eigen::Matrix<T, 3, 1>& Pi, const Eigen::Quaternion<T>& Qi, const Eigen::Matrix<T, 3, 1>& Vi,
    const Eigen::Matrix<T, 3, 1>& Bai, const Eigen::Matrix<T, 3, 1>& Bgi, const Eigen::Matrix<T, 3, 1>& Pj,
    const Eigen::Quaternion<T>& Qj, const Eigen::Matrix<T, 3, 1>& Vj, const Eigen::Matrix<T, 3, 1>& Baj,
    const Eigen::Matrix<T, 3, 1>& Bgj, const Eigen::Vector3d& g_w) const {
  using V3 = Eigen::Matrix<T, 3, 1>;
  const V3 dba = Bai - lin_ba_.cast<T>();
  const V3 dbg = Bgi - lin_bg_.cast<T>();
  const Eigen::Matrix<T, 3, 3> J_p_ba = jacobian_.block<3, 3>(ImuIdx::P, ImuIdx::BA).cast<T>();
  const Eigen::Matrix<T, 3, 3> J_p_bg = jacobian_.block<3, 3>(ImuIdx::P, ImuIdx::BG).cast<T>();
  const Eigen::Matrix<T, 3, 3> J_q_bg = jacobian_.block<3, 3>(ImuIdx::R, ImuIdx::BG).cast<T>();
  const Eigen::Matrix<T, 3, 3> J_v_ba = jacobian_.block<3, 3>(ImuIdx::V, ImuIdx::BA).cast<T>();
  const Eigen::Matrix<T, 3, 3> J_v_bg = jacobian_.block<3, 3>(ImuIdx::V, ImuIdx::BG).cast<T>();
  // First-order bias correction; the rotation correction uses the exact exponential map.
  const V3 phi = J_q_bg * dbg;
  const T th2 = phi.squaredNorm();
  Eigen::Quaternion<T> dq;
  if (th2 > T(1e-20)) {
    const T th = sqrt(th2);
    const V3 axis = phi / th;
    dq = Eigen::Quaternion<T>(cos(th / T(2)), axis.x() * sin(th / T(2)), axis.y() * sin(th / T(2)),
                              axis.z() * sin(th / T(2)));
  } else {
    dq = Eigen::Quaternion<T>(T(1), phi.x() / T(2), phi.y() / T(2), phi.z() / T(2));
  }
  const Eigen::Quaternion<T> corr_q = delta_q_.cast<T>() * dq;
  const V3 corr_v = delta_v_.cast<T>() + J_v_ba * dba + J_v_bg * dbg;
  const V3 corr_p = delta_p_.cast<T>() + J_p_ba * dba + J_p_bg * dbg;
  const T dt(sum_dt_);
  // A new vector for T = Jet; only for T = double does Eigen's cast return a reference.
  const V3 g = g_w.cast<T>();  // NOLINT(performance-unnecessary-copy-initialization)
  const Eigen::Quaternion<T> Qi_inv = Qi.conjugate();
  Eigen::Matrix<T, 15, 1> r;
  r.template segment<3>(ImuIdx::P) = Qi_inv * (Pj - Pi - Vi * dt - T(0.5) * g * dt * dt) - corr_p;
  const Eigen::Quaternion<T> q_err = corr_q.conjugate() * (Qi_inv * Qj);
  // 2 * vec(q_err), sign chosen so that q and -q give the same residual.
  r.template segment<3>(ImuIdx::R) = (q_err.w() < T(0) ? T(-2) : T(2)) * q_err.vec();
  r.template segment<3>(ImuIdx::V) = Qi_inv * (Vj - Vi - g * dt) - corr_v;
  r.template segment<3>(ImuIdx::BA) = Baj - Bai;
  r.template segment<3>(ImuIdx::BG) = Bgj - Bgi;
  return r;
}

}  // namespace gf
