// Anchor filter of the GNSS fusion (default mode, options.gnss.pose_coupling = false): an
// extended Kalman filter over the states that GNSS observes and the local RGB-D + IMU + wheel
// estimate cannot, fed with the raw pseudoranges and Dopplers of each screened satellite at the
// local antenna state of the epoch (interpolated between the two bracketing window frames):
//   x = [anchor (ENU origin of the local world frame w, m, 3), yaw of w in ENU (rad),
//        c * receiver clock drift (m/s), c * receiver clock bias per clock group (m, 4)]
//   p_enu = Rz(yaw) * p_w + anchor,  p_ecef = ref_ecef + R_ecef_enu * p_enu   (gnss_factors.hpp)
// The local poses are measurements here, not states: GNSS never pulls the local trajectory
// (its vertical or its shape); it fixes the gauge the local estimate leaves free (position,
// yaw), which drifts slowly with the distance travelled. Process noise: random walk of the
// anchor per metre travelled (horizontal / vertical), of the yaw per metre (about the current
// position, so a yaw step does not move the current ENU position), of the clock bias and drift
// per second (two-state receiver clock, common to all constellations: constant inter-system
// biases). Each measurement row is tested against the predicted
// state (normalized innovation > gate_sigmas -> rejected, NLOS/multipath) and Huber-weighted.
// Works with fewer than four satellites: the clock is predicted from its drift.
#pragma once

#include <map>

#include <Eigen/Core>

#include "estimator/gnss_fusion/gnss_factors.hpp"
#include "estimator/gnss_fusion/sat_screening.hpp"

namespace gf::gnss_fusion {

struct AnchorFilterNoise {
  double anchor_h_m = 0.03;        // horizontal anchor random walk, m / sqrt(m travelled)
  double anchor_v_m = 0.01;        // vertical anchor random walk, m / sqrt(m travelled)
  double yaw_rad = 0.002;          // yaw random walk, rad / sqrt(m travelled)
  double clock_bias_m = 0.1;       // c * sqrt(Sf): white frequency noise, m / sqrt(s)
  double clock_drift_mps = 0.2;    // c * sqrt(Sg): random-walk frequency noise, m/s / sqrt(s)
  double gate_sigmas = 4.0;        // normalized innovation above -> the satellite is rejected
  double huber_k = 1.5;            // Huber threshold on normalized innovations
};

/// Initial state of the filter (from the global initialization).
struct AnchorFilterInit {
  EnuReference ref;
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();  // m
  double yaw = 0;                                    // rad
  double drift_mps = 0;                              // c * clock drift, m/s
  std::map<int, double> clock_m;                     // c * clock bias per group, m
  double sigma_anchor_h_m = 1.0, sigma_anchor_v_m = 2.0, sigma_yaw_rad = 0.05;  // 8 SPP epochs
  double t_s = 0;                                    // time of this state, s
};

/// What one epoch's update did.
struct AnchorUpdate {
  int pr_used = 0, dopp_used = 0;  // rows in the update
  int gated = 0;                   // satellites rejected by the innovation test
};

class AnchorFilter {
 public:
  static constexpr int kN = 5 + kClockGroups;
  using Vec = Eigen::Matrix<double, kN, 1>;
  using Mat = Eigen::Matrix<double, kN, kN>;

  void reset(const AnchorFilterInit& init);
  /// Re-initialization after a long outage or a divergence: the anchor, yaw and clocks become
  /// uncertain again (1-sigma, m / rad), keeping their values as the starting guess.
  void inflate(double sigma_h_m, double sigma_v_m, double sigma_yaw_rad);
  /// Propagates to time t_s (s) after dist_m (m) of travel; p_w: antenna in w now (m).
  void predict(double t_s, double dist_m, const Eigen::Vector3d& p_w, const AnchorFilterNoise& n);
  /// Updates with the usable satellites of e (sets Reject::Residual on gated ones). p_w, v_w:
  /// local antenna position (m) and velocity (m/s) at the epoch. use_doppler: Doppler rows too.
  AnchorUpdate update(PreparedEpoch& e, const Eigen::Vector3d& p_w, const Eigen::Vector3d& v_w,
                      const AnchorFilterNoise& n, bool use_doppler);

  const EnuReference& ref() const { return ref_; }
  Eigen::Vector3d anchor() const { return x_.head<3>(); }
  double yaw() const { return x_(3); }
  double drift() const { return x_(4); }
  /// Predicted clock per group that has been estimated (m).
  std::map<int, double> clocks() const;
  Eigen::Vector3d toEcef(const Eigen::Vector3d& p_w) const;
  /// 1-sigma of the anchor (E, N, U; m) and yaw (rad).
  Eigen::Vector4d sigmas() const;
  double time() const { return t_s_; }

 private:
  EnuReference ref_;
  Vec x_ = Vec::Zero();
  Mat P_ = Mat::Identity();
  bool has_clock_[kClockGroups] = {false, false, false, false};
  double t_s_ = 0;
};

}  // namespace gf::gnss_fusion
