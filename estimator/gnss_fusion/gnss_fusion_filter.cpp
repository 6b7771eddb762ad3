// GnssFusion, default path (pose_coupling = false): each new epoch, once two window frames
// bracket it, is screened at the anchor filter's predicted receiver position, gated on the
// speed at the epoch, and updates the anchor filter (anchor_filter.hpp). Also: re-initialization
// after a long outage or a divergence, and the per-epoch events.
#include <cmath>

#include "estimator/gnss_fusion/gnss_fusion.hpp"

namespace gf {

using namespace gnss_fusion;

namespace {

AnchorFilterNoise filterNoise(const GnssFusionOptions& o) {
  AnchorFilterNoise n;
  n.anchor_h_m = o.anchor_rw_h_m;
  n.anchor_v_m = o.anchor_rw_v_m;
  n.yaw_rad = o.yaw_rw_rad;
  n.clock_bias_m = o.clock_bias_rw_m;
  n.clock_drift_mps = o.clock_drift_rw_mps;
  n.gate_sigmas = o.innovation_sigmas;
  n.huber_k = o.huber_pr;
  return n;
}

constexpr double kReinitSigmaHM = 5.0, kReinitSigmaVM = 5.0, kReinitSigmaYawRad = 0.1;

}  // namespace

void GnssFusion::startFilter(const GlobalInitResult& r, TimeNs t_last, const Eigen::Vector3d& p_w_last) {
  AnchorFilterInit in;
  in.ref = r.ref;
  in.anchor = r.anchor_enu;
  in.yaw = r.yaw_rad;
  in.drift_mps = r.drift_mps.empty() ? 0.0 : r.drift_mps.back();
  if (!r.clock_m.empty()) in.clock_m = r.clock_m.back();
  in.t_s = toSec(t_last);
  filter_.reset(in);
  last_update_t_ = t_last;
  last_p_w_ = p_w_last;
  gated_run_ = 0;
}

bool GnssFusion::lowSpeedAt(TimeNs t, double speed) {
  const bool slow = gatedSpeed(speed);
  if (slow != lowspeed_) emit(t, slow ? "gnss_lowspeed_start" : "gnss_lowspeed_end", {{"speed_mps", speed}});
  lowspeed_ = slow;
  return slow;
}

void GnssFusion::filterEpochs(const Window& w) {
  for (auto& b : epochs_) {
    std::size_t i = 0;
    double u = 0;
    if (b.filtered || !bracket(w, b.raw.t_ns, &i, &u)) continue;
    filterOne(b, w, i, u);
  }
  if (!initialized_) return;
  cur_.ref = filter_.ref();
  cur_.anchor = filter_.anchor();
  yaw_block_[0] = filter_.yaw();
}

void GnssFusion::filterOne(Buffered& b, const Window& w, std::size_t i, double u) {
  b.filtered = true;
  Eigen::Vector3d v_w;
  const Eigen::Vector3d p_w = antennaLocal(w, i, u, &v_w);
  const double speed = v_w.head<2>().norm();
  const bool slow = lowSpeedAt(b.raw.t_ns, speed);
  if (!initialized_) {  // screened at the SPP fix, for the events and the degraded state only
    if (b.spp_ok) {
      b.prepared = prepareEpoch(b.raw, *nav_, b.spp_ecef, opt_);
      if (opt_.use_residual_check) residualTest(b.prepared, b.spp_ecef, nullptr, opt_);
    }
    emitEpoch(b, "not_initialized", speed, nullptr);
    return;
  }
  const double t = toSec(b.raw.t_ns);
  const AnchorFilterNoise n = filterNoise(opt_);
  filter_.predict(t, (p_w - last_p_w_).norm(), p_w, n);
  last_p_w_ = p_w;
  b.prepared = prepareEpoch(b.raw, *nav_, filter_.toEcef(p_w), opt_);
  const int screened = b.prepared.usable();
  AnchorUpdate up;
  if (!slow) {
    if (!opt_.use_residual_check) {
      AnchorFilterNoise wide = n;
      wide.gate_sigmas = 1e9;
      up = filter_.update(b.prepared, p_w, v_w, wide, opt_.use_doppler);
    } else {
      up = filter_.update(b.prepared, p_w, v_w, n, opt_.use_doppler);
    }
    if (up.pr_used > 0) last_update_t_ = b.raw.t_ns;
    checkReinit(b.raw.t_ns, screened, up);
  }
  emitEpoch(b, slow ? "lowspeed" : "none", speed, &up);
}

void GnssFusion::checkReinit(TimeNs t, int screened, const AnchorUpdate& up) {
  gated_run_ = (screened >= 4 && up.pr_used == 0) ? gated_run_ + 1 : 0;
  const double outage = last_update_t_ >= 0 ? toSec(t - last_update_t_) : 0.0;
  const char* why = nullptr;
  if (gated_run_ >= opt_.reinit_gated_epochs) why = "diverged";
  else if (screened >= 4 && outage > opt_.reinit_outage_s) why = "outage";
  if (!why) return;
  filter_.inflate(kReinitSigmaHM, kReinitSigmaVM, kReinitSigmaYawRad);
  emit(t, "gnss_reinit", {{"reason", why}, {"outage_s", outage}});
  gated_run_ = 0;
  last_update_t_ = t;
}

void GnssFusion::emitEpoch(const Buffered& b, const char* gated, double speed, const AnchorUpdate* up) {
  std::map<std::string, int> counts;
  for (const auto& s : b.prepared.sats) {
    if (s.reject == Reject::NoEphemeris) continue;
    ++counts[rejectName(s.reject)];
    if (!s.usable())
      emitTyped(b.raw.t_ns, ev::GnssSatelliteRejected{systemLetter(s.sys), s.prn, rejectName(s.reject),
                                                      s.el_rad * 180 / M_PI, s.residual_m});
  }
  const int usable = b.prepared.usable();
  degraded_.addEpoch(b.raw.t_ns, b.prepared.acquiring(), usable);
  nlohmann::json j = {{"rejected", counts}, {"speed_mps", speed}};
  if (up) {
    const Eigen::Vector4d sg = filter_.sigmas();
    j["dopp_used"] = up->dopp_used;
    j["sigma_enu_m"] = {sg(0), sg(1), sg(2)};
    j["sigma_yaw_rad"] = sg(3);
  }
  emitTyped(b.raw.t_ns, ev::GnssEpoch{static_cast<int>(b.raw.obs.size()), usable, gated, up ? up->pr_used : 0}, j);
}

}  // namespace gf
