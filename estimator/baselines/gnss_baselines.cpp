#include "estimator/baselines/gnss_baselines.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "estimator/gnss/geodesy.hpp"

namespace gf {
namespace {

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }
constexpr double kInitDistanceM = 5.0;   // dead-reckoned travel before the yaw is fixed, m
constexpr double kGateSigmas = 5.0;      // innovations above are rejected
constexpr double kHeightAlpha = 0.1;     // low-pass gain of the SPP height

}  // namespace

void GnssBaseline::setNavigation(std::shared_ptr<const gnss::NavData> nav, const Eigen::Vector3d& origin_ecef,
                                 const Eigen::Vector3d& p_i_a) {
  nav_ = std::move(nav);
  origin_ecef_ = origin_ecef;
  const gnss::Geodetic g = gnss::ecefToGeodetic(origin_ecef);
  R_enu_ecef_ = gnss::enuFromEcefRotation(g.lat_rad, g.lon_rad);
  p_i_a_ = p_i_a;
  spp_opt_.elevation_mask_deg = 15.0;
}

bool GnssBaseline::fixEnu(const GnssEpoch& e, Eigen::Vector3d* enu, double* sigma_h_m) {
  if (!nav_) return false;
  const gnss::SppResult r = gnss::solveSpp(e, *nav_, spp_opt_);
  if (!r.valid) return false;
  *enu = R_enu_ecef_ * (r.pos_ecef_m - origin_ecef_);
  *sigma_h_m = std::max(0.5, 0.7 * r.hdop);
  return true;
}

void SppBaseline::feed(const Measurement& m) {
  const auto* e = std::get_if<GnssEpoch>(&m);
  Eigen::Vector3d enu;
  double sh = 0;
  if (!e || !fixEnu(*e, &enu, &sh)) return;
  if (have_last_ && (enu - last_enu_).head<2>().norm() > 1.0) {
    yaw_ = std::atan2(enu.y() - last_enu_.y(), enu.x() - last_enu_.x());
    last_enu_ = enu;
  } else if (!have_last_) {
    last_enu_ = enu;
    have_last_ = true;
  }
  const Eigen::Quaterniond q = baseline_detail::yawRotation(yaw_);
  baseline_detail::appendPose(traj_, e->t_ns, Pose(q, enu - q * p_i_a_));
}

LooseSppFusion::LooseSppFusion(const Calibration& calib) : calib_(calib) {}

void LooseSppFusion::predict(const WheelSample& s) {
  if (!have_wheel_) {
    last_wheel_ = s, have_wheel_ = true;
    return;
  }
  const double dt = toSec(s.t_ns - last_wheel_.t_ns);
  last_wheel_ = s;
  if (dt <= 0 || dt > 1.0) return;
  auto step = [&](Eigen::Vector3d& x) {
    const double th = x.z() + 0.5 * s.omega_radps * dt;
    x += Eigen::Vector3d(s.v_mps * std::cos(th) * dt, s.v_mps * std::sin(th) * dt, s.omega_radps * dt);
  };
  if (!initialized_) {
    if (have_first_) step(dr_);
    return;
  }
  const double th = x_.z() + 0.5 * s.omega_radps * dt;
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  F(0, 2) = -s.v_mps * std::sin(th) * dt;
  F(1, 2) = s.v_mps * std::cos(th) * dt;
  step(x_);
  const double qv = std::pow(calib_.wheel_v_n, 2) * dt, qw = std::pow(calib_.wheel_w_n, 2) * dt;
  Eigen::Matrix3d Q = Eigen::Matrix3d::Zero();
  Q(0, 0) = Q(1, 1) = qv + 1e-4 * dt;
  Q(2, 2) = qw;
  P_ = F * P_ * F.transpose() + Q;
  output(s.t_ns);
}

void LooseSppFusion::tryInit(const Eigen::Vector3d& enu) {
  if (!have_first_) {
    first_enu_ = enu, have_first_ = true, dr_.setZero();
    return;
  }
  if (dr_.head<2>().norm() < kInitDistanceM) return;
  const Eigen::Vector2d d = (enu - first_enu_).head<2>();
  const double offset = wrap(std::atan2(d.y(), d.x()) - std::atan2(dr_.y(), dr_.x()));
  x_ = Eigen::Vector3d(enu.x(), enu.y(), wrap(dr_.z() + offset));
  P_ = Eigen::Vector3d(4.0, 4.0, 0.05).asDiagonal();
  height_ = enu.z();
  initialized_ = true;
}

void LooseSppFusion::update(const Eigen::Vector3d& enu, double sigma_h, TimeNs t) {
  const Eigen::Vector3d p_o_a = calib_.T_i_o.inverse() * p_i_a_;  // antenna in the wheel frame
  const double c = std::cos(x_.z()), s = std::sin(x_.z());
  const Eigen::Vector2d h(x_.x() + c * p_o_a.x() - s * p_o_a.y(), x_.y() + s * p_o_a.x() + c * p_o_a.y());
  Eigen::Matrix<double, 2, 3> H;
  H << 1, 0, -s * p_o_a.x() - c * p_o_a.y(), 0, 1, c * p_o_a.x() - s * p_o_a.y();
  const Eigen::Vector2d y = enu.head<2>() - h;
  const Eigen::Matrix2d S = H * P_ * H.transpose() + sigma_h * sigma_h * Eigen::Matrix2d::Identity();
  if (y.dot(S.ldlt().solve(y)) > kGateSigmas * kGateSigmas) return;
  const Eigen::Matrix<double, 3, 2> K = P_ * H.transpose() * S.inverse();
  x_ += K * y;
  x_.z() = wrap(x_.z());
  P_ = (Eigen::Matrix3d::Identity() - K * H) * P_;
  height_ += kHeightAlpha * (enu.z() - p_o_a.z() - height_);
  output(t);
}

void LooseSppFusion::output(TimeNs t) {
  const Pose T_w_o(baseline_detail::yawRotation(x_.z()), Eigen::Vector3d(x_.x(), x_.y(), height_));
  baseline_detail::appendPose(traj_, t, T_w_o * calib_.T_i_o.inverse());
}

void LooseSppFusion::feed(const Measurement& m) {
  if (const auto* w = std::get_if<WheelSample>(&m)) {
    predict(*w);
    return;
  }
  const auto* e = std::get_if<GnssEpoch>(&m);
  Eigen::Vector3d enu;
  double sh = 0;
  if (!e || !fixEnu(*e, &enu, &sh)) return;
  if (!initialized_) tryInit(enu);
  else update(enu, sh, e->t_ns);
}

}  // namespace gf
