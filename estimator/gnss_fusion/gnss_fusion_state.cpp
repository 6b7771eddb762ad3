// GnssFusion: after-solve bookkeeping, global initialization, degraded/recovered, ENU output
// and marginalization of the GNSS factors of the oldest frame.
#include <cmath>

#include <ceres/loss_function.h>

#include "estimator/gnss/geodesy.hpp"
#include "estimator/gnss_fusion/gnss_fusion.hpp"

namespace gf {

using namespace gnss_fusion;

void GnssFusion::afterSolve(const Window& w) {
  if (!nav_ || w.size() < 2) return;
  for (auto& b : epochs_) {
    std::size_t i = 0;
    double u = 0;
    if (!bracket(w, b.raw.t_ns, &i, &u)) continue;
    b.p_w = antennaLocal(w, i, u, &b.v_w);
    b.has_local = true;
  }
  if (!opt_.pose_coupling) filterEpochs(w);
  if (initialized_) {
    AnchorState a = cur_;
    a.yaw = yaw_block_[0];
    for (std::size_t k = 0; k < w.size(); ++k) anchor_at_[w[k].t_ns] = a;
    auto it = clocks_.find(w.back().id);
    if (it != clocks_.end() && (it->second.has[0] || it->second.has[1] || it->second.has[2] || it->second.has[3])) {
      last_clock_ = it->second;
      last_clock_t_ = w.back().t_ns;
    }
  } else {
    tryGlobalInit(w);
  }
  trackDegraded(w.back().t_ns);
}

void GnssFusion::tryGlobalInit(const Window& w) {
  if (lowspeed_) return;
  const TimeNs t_new = w.back().t_ns;
  std::vector<InitSample> samples;
  double dist = 0;
  for (const auto& b : epochs_) {
    if (!b.has_local || !b.spp_ok || toSec(t_new - b.raw.t_ns) > opt_.init_span_s) continue;
    InitSample s;
    s.epoch = prepareEpoch(b.raw, *nav_, b.spp_ecef, opt_);
    if (opt_.use_residual_check) residualTest(s.epoch, b.spp_ecef, nullptr, opt_);
    s.spp_ecef = b.spp_ecef;
    s.p_w = b.p_w;
    s.v_w = b.v_w;
    if (!samples.empty()) dist += (s.p_w - samples.back().p_w).head<2>().norm();
    samples.push_back(std::move(s));
  }
  if (static_cast<int>(samples.size()) < opt_.init_min_epochs || dist < opt_.init_min_distance_m) return;
  const GlobalInitResult r = globalInit(samples);
  if (!r.ok) {
    if (r.status != last_init_status_) emit(t_new, "gnss_init_failed", {{"status", r.status}});
    last_init_status_ = r.status;
    return;
  }
  initialized_ = true;
  if (!opt_.pose_coupling) startFilter(r, samples.back().epoch.t_ns, samples.back().p_w);
  cur_.ref = r.ref;
  cur_.anchor = r.anchor_enu;
  yaw_block_[0] = r.yaw_rad;
  last_clock_ = FrameClock{};
  for (const auto& [g, b] : r.clock_m.back()) last_clock_.bias[g] = b, last_clock_.has[g] = true;
  last_clock_.drift = r.drift_mps.back();
  last_clock_t_ = samples.back().epoch.t_ns;
  const gnss::Geodetic llh = gnss::ecefToGeodetic(r.ref.ref_ecef + r.ref.R_ecef_enu * r.anchor_enu);
  emit(t_new, "gnss_initialized",
       {{"epochs", samples.size()}, {"distance_m", dist}, {"yaw_deg", r.yaw_rad * 180 / M_PI},
        {"yaw_scale", r.yaw_scale}, {"pr_rms", r.pr_rms_m}, {"dopp_rms_mps", r.dopp_rms_mps},
        {"lat_deg", llh.lat_rad * 180 / M_PI}, {"lon_deg", llh.lon_rad * 180 / M_PI},
        {"height_m", llh.height_m}});
}

void GnssFusion::trackDegraded(TimeNs t) {
  const auto tr = degraded_.check(t);
  if (!tr) return;
  if (tr->degraded)
    emit(t, "gnss_degraded", {{"since_s", tr->since_s}, {"available", tr->available}, {"usable", tr->usable},
                              {"min_sats", opt_.degraded_min_sats}});
  else
    emit(t, "gnss_recovered", {{"available", tr->available}, {"usable", tr->usable}});
}

std::optional<std::pair<Eigen::Vector3d, double>> GnssFusion::anchor() const {
  if (!initialized_) return std::nullopt;
  return std::make_pair(Eigen::Vector3d(cur_.ref.ref_ecef + cur_.ref.R_ecef_enu * cur_.anchor), yaw_block_[0]);
}

std::vector<std::pair<TimeNs, Pose>> GnssFusion::toEnu(const std::vector<std::pair<TimeNs, Pose>>& local,
                                                       const Eigen::Vector3d& origin_ecef) const {
  std::vector<std::pair<TimeNs, Pose>> out;
  const gnss::Geodetic o = gnss::ecefToGeodetic(origin_ecef);
  const Eigen::Matrix3d R_enu_ecef = gnss::enuFromEcefRotation(o.lat_rad, o.lon_rad);
  for (const auto& [t, T] : local) {
    const auto it = anchor_at_.find(t);
    if (it == anchor_at_.end()) continue;
    const AnchorState& a = it->second;
    const Eigen::Matrix3d Rz = Eigen::AngleAxisd(a.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d p_ecef = a.ref.ref_ecef + a.ref.R_ecef_enu * (Rz * T.p + a.anchor);
    const Eigen::Matrix3d R = R_enu_ecef * a.ref.R_ecef_enu * Rz;
    out.emplace_back(t, Pose(Eigen::Quaterniond(R * T.q.toRotationMatrix()).normalized(),
                             R_enu_ecef * (p_ecef - origin_ecef)));
  }
  return out;
}

void GnssFusion::addMarginalization(MarginalizationInfo& info, Window& w, MargTerms& keep) {
  if (!initialized_ || w.size() < 2 || !opt_.pose_coupling) return;
  auto i0 = clocks_.find(w[0].id);
  if (i0 == clocks_.end()) return;
  FrameClock& c0 = i0->second;
  auto add = [&](ceres::CostFunction* f, ceres::LossFunction* l, const std::vector<double*>& blocks,
                 const std::vector<int>& drop) {
    keep.costs.emplace_back(f);
    if (l) keep.losses.emplace_back(l);
    info.addResidualBlock(f, l, blocks, drop);
  };
  // Frame 0's clock blocks are always dropped (the old prior may hold them).
  for (int g = 0; g < kClockGroups; ++g)
    if (c0.has[g]) add(ScalarPrior::create(c0.bias[g], 1e3), nullptr, {c0.bias + g}, {0});
  add(ScalarPrior::create(c0.drift, 1e2), nullptr, {&c0.drift}, {0});
  if (anchor_prior_added_) {
    add(anchorPrior(), nullptr, {cur_.anchor.data(), yaw_block_}, {});
    if (opt_.window_gauge_prior) add(framePrior(), nullptr, {w[0].pose}, {0});
  }
  auto i1 = clocks_.find(w[1].id);
  if (i1 == clocks_.end() || last_groups_.empty()) return;
  FrameClock& c1 = i1->second;
  const double dt = toSec(w[1].t_ns - w[0].t_ns);
  for (int g : last_groups_)
    if (c0.has[g] && c1.has[g])
      add(ClockBiasDriftFactor::create(dt, opt_.clock_bias_rw_m), nullptr, {c0.bias + g, c1.bias + g, &c0.drift, &c1.drift}, {0, 2});
  add(DriftSmoothFactor::create(dt, opt_.clock_drift_rw_mps), nullptr, {&c0.drift, &c1.drift}, {0});
  for (const auto& b : epochs_) {
    std::size_t i = 0;
    double u = 0;
    if (!b.in_problem || !bracket(w, b.raw.t_ns, &i, &u) || i != 0) continue;
    for (const SatMeas& s : b.prepared.sats) {
      const int g = clockGroup(s.sys);
      if (!s.usable() || !c0.has[g] || !c1.has[g]) continue;
      add(PseudorangeFactor::create(PseudorangeFactor(s.pr_m, s.sat_pos, s.corr_m, s.sigma_pr_m, u, lever_i_, cur_.ref)),
          new ceres::HuberLoss(opt_.huber_pr),
          {w[0].pose, w[1].pose, c0.bias + g, c1.bias + g, cur_.anchor.data(), yaw_block_}, {0, 2});
      if (opt_.use_doppler && s.has_doppler)
        add(DopplerFactor::create(DopplerFactor(s.rr_mps, s.los, s.sat_vel, s.sat_drift_mps, s.sigma_rr_mps, u, cur_.ref)),
            new ceres::HuberLoss(opt_.huber_pr), {w[0].sb, w[1].sb, &c0.drift, &c1.drift, yaw_block_}, {0, 2});
    }
  }
}

}  // namespace gf
