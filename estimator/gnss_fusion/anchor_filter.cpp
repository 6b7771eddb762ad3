#include "estimator/gnss_fusion/anchor_filter.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

namespace gf::gnss_fusion {
namespace {

constexpr int kYaw = 3, kDrift = 4, kClk = 5;
constexpr double kFreshClockVar = 1e4;  // variance of a clock group seen for the first time, m^2

/// d/dyaw of Rz(yaw) * v.
Eigen::Vector3d dRz(double yaw, const Eigen::Vector3d& v) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {-s * v.x() - c * v.y(), c * v.x() - s * v.y(), 0.0};
}

struct Row {
  Eigen::Matrix<double, 1, AnchorFilter::kN> h;
  double nu = 0, var = 1;
};

/// Innovation test and Huber weight of one row; false when the row is gated.
bool admit(Row& r, const AnchorFilter::Mat& P, const AnchorFilterNoise& n) {
  const double S = (r.h * P * r.h.transpose())(0, 0) + r.var;
  const double z = std::abs(r.nu) / std::sqrt(S);
  if (z > n.gate_sigmas) return false;
  if (z > n.huber_k) r.var *= z / n.huber_k;
  return true;
}

}  // namespace

void AnchorFilter::reset(const AnchorFilterInit& init) {
  ref_ = init.ref;
  x_.setZero();
  P_.setZero();
  x_.head<3>() = init.anchor;
  x_(kYaw) = init.yaw;
  x_(kDrift) = init.drift_mps;
  P_(0, 0) = P_(1, 1) = init.sigma_anchor_h_m * init.sigma_anchor_h_m;
  P_(2, 2) = init.sigma_anchor_v_m * init.sigma_anchor_v_m;
  P_(kYaw, kYaw) = init.sigma_yaw_rad * init.sigma_yaw_rad;
  P_(kDrift, kDrift) = 1.0;
  for (int g = 0; g < kClockGroups; ++g) {
    has_clock_[g] = init.clock_m.count(g) > 0;
    x_(kClk + g) = has_clock_[g] ? init.clock_m.at(g) : 0.0;
    // The init's clocks are correlated with its anchor: as uncertain as the vertical.
    P_(kClk + g, kClk + g) = has_clock_[g] ? P_(2, 2) + 1.0 : kFreshClockVar;
  }
  t_s_ = init.t_s;
}

void AnchorFilter::inflate(double sigma_h_m, double sigma_v_m, double sigma_yaw_rad) {
  P_.setZero();
  P_(0, 0) = P_(1, 1) = sigma_h_m * sigma_h_m;
  P_(2, 2) = sigma_v_m * sigma_v_m;
  P_(kYaw, kYaw) = sigma_yaw_rad * sigma_yaw_rad;
  P_(kDrift, kDrift) = 1.0;
  for (int g = 0; g < kClockGroups; ++g) has_clock_[g] = false;
  for (int g = 0; g < kClockGroups; ++g) P_(kClk + g, kClk + g) = kFreshClockVar;
}

void AnchorFilter::predict(double t_s, double dist_m, const Eigen::Vector3d& p_w, const AnchorFilterNoise& n) {
  const double dt = std::max(0.0, t_s - t_s_);
  Mat F = Mat::Identity();
  for (int g = 0; g < kClockGroups; ++g) F(kClk + g, kDrift) = dt;
  x_ = F * x_;
  P_ = F * P_ * F.transpose();
  // Two-state receiver clock (white frequency Sf, random-walk frequency Sg): one oscillator for
  // every constellation, so the noise is common to all clock groups (the inter-system biases
  // stay constant).
  const double sg = n.clock_drift_mps * n.clock_drift_mps;
  const double q11 = clockBiasVariance(dt, n.clock_bias_m, n.clock_drift_mps), q12 = sg * dt * dt / 2.0;
  for (int g = 0; g < kClockGroups; ++g) {
    for (int h = 0; h < kClockGroups; ++h) P_(kClk + g, kClk + h) += q11;
    P_(kClk + g, kDrift) += q12;
    P_(kDrift, kClk + g) += q12;
  }
  P_(kDrift, kDrift) += sg * dt;
  const double d = std::max(0.0, dist_m);
  P_(0, 0) += n.anchor_h_m * n.anchor_h_m * d;
  P_(1, 1) += n.anchor_h_m * n.anchor_h_m * d;
  P_(2, 2) += n.anchor_v_m * n.anchor_v_m * d;
  Vec G = Vec::Zero();  // yaw step about the current position: the anchor compensates
  G.head<3>() = -dRz(x_(kYaw), p_w);
  G(kYaw) = 1.0;
  P_ += G * G.transpose() * (n.yaw_rad * n.yaw_rad * d);
  t_s_ = std::max(t_s_, t_s);
}

std::map<int, double> AnchorFilter::clocks() const {
  std::map<int, double> out;
  for (int g = 0; g < kClockGroups; ++g)
    if (has_clock_[g]) out[g] = x_(kClk + g);
  return out;
}

Eigen::Vector3d AnchorFilter::toEcef(const Eigen::Vector3d& p_w) const {
  return ref_.ref_ecef + ref_.R_ecef_enu * (rotZ(x_(kYaw), p_w) + x_.head<3>());
}

Eigen::Vector4d AnchorFilter::sigmas() const {
  return Eigen::Vector4d(std::sqrt(P_(0, 0)), std::sqrt(P_(1, 1)), std::sqrt(P_(2, 2)), std::sqrt(P_(kYaw, kYaw)));
}

AnchorUpdate AnchorFilter::update(PreparedEpoch& e, const Eigen::Vector3d& p_w, const Eigen::Vector3d& v_w,
                                  const AnchorFilterNoise& n, bool use_doppler) {
  AnchorUpdate out;
  const Eigen::Vector3d rx = toEcef(p_w);
  const Eigen::Matrix3d& R = ref_.R_ecef_enu;
  // Clock groups seen for the first time: seeded at their median residual, very uncertain.
  std::map<int, std::vector<double>> fresh;
  for (const SatMeas& s : e.sats)
    if (s.usable() && !has_clock_[clockGroup(s.sys)]) fresh[clockGroup(s.sys)].push_back(s.pr_m - modelRange(s, rx));
  for (auto& [g, v] : fresh) {
    x_(kClk + g) = medianOf(std::move(v));
    P_.row(kClk + g).setZero();
    P_.col(kClk + g).setZero();
    P_(kClk + g, kClk + g) = kFreshClockVar;
    has_clock_[g] = true;
  }
  std::vector<Row> rows;
  for (SatMeas& s : e.sats) {
    if (!s.usable()) continue;
    const int g = clockGroup(s.sys);
    const Eigen::Vector3d los = (s.sat_pos - rx).normalized();
    const Eigen::Vector3d g_enu = R.transpose() * los;
    Row r;
    r.h.setZero();
    r.h.head<3>() = -g_enu.transpose();
    r.h(kYaw) = -g_enu.dot(dRz(x_(kYaw), p_w));
    r.h(kClk + g) = 1.0;
    r.nu = s.pr_m - modelRange(s, rx) - x_(kClk + g);
    r.var = s.sigma_pr_m * s.sigma_pr_m;
    s.residual_m = r.nu;
    if (!admit(r, P_, n)) {
      s.reject = Reject::Residual;
      ++out.gated;
      continue;
    }
    rows.push_back(r);
    ++out.pr_used;
    if (!use_doppler || !s.has_doppler) continue;
    const Eigen::Vector3d v_ecef = R * rotZ(x_(kYaw), v_w);
    Row d;
    d.h.setZero();
    d.h(kYaw) = -g_enu.dot(dRz(x_(kYaw), v_w));
    d.h(kDrift) = 1.0;
    d.nu = s.rr_mps - (los.dot(s.sat_vel - v_ecef) + x_(kDrift) - s.sat_drift_mps);
    d.var = s.sigma_rr_mps * s.sigma_rr_mps;
    if (!admit(d, P_, n)) continue;
    rows.push_back(d);
    ++out.dopp_used;
  }
  if (rows.empty()) return out;
  const long m = static_cast<long>(rows.size());
  Eigen::MatrixXd H(m, kN);
  Eigen::VectorXd nu(m), rv(m);
  for (long i = 0; i < m; ++i) H.row(i) = rows[static_cast<std::size_t>(i)].h, nu(i) = rows[static_cast<std::size_t>(i)].nu,
                               rv(i) = rows[static_cast<std::size_t>(i)].var;
  const Eigen::MatrixXd S = H * P_ * H.transpose() + Eigen::MatrixXd(rv.asDiagonal());
  const Eigen::MatrixXd K = P_ * H.transpose() * S.ldlt().solve(Eigen::MatrixXd::Identity(m, m));
  x_ += K * nu;
  const Eigen::MatrixXd IKH = Eigen::MatrixXd::Identity(kN, kN) - K * H;
  P_ = IKH * P_ * IKH.transpose() + K * rv.asDiagonal() * K.transpose();
  P_ = 0.5 * (P_ + P_.transpose()).eval();
  return out;
}

}  // namespace gf::gnss_fusion
