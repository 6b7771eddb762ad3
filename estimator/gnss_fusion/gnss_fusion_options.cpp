#include "estimator/gnss_fusion/gnss_fusion_options.hpp"

#include "estimator/io/strict_yaml.hpp"

namespace gf {
namespace {

#define GF_GNSS_SCALARS(X)                                                                    \
  X(enable) X(nav_file) X(use_elevation_mask) X(elevation_mask_deg) X(use_std_check)          \
  X(max_pr_std_m) X(max_dopp_std_hz) X(use_track_check) X(min_track_count) X(use_cn0_check)  \
  X(min_cn0_dbhz) X(use_residual_check) X(residual_max_m) X(residual_sigmas)                  \
  X(use_lowspeed_gate) X(lowspeed_mps) X(degraded_after_s) X(pr_sigma_m) X(dopp_sigma_mps)   \
  X(huber_pr) X(clock_bias_rw_m) X(clock_drift_rw_mps) X(anchor_prior_m) X(yaw_prior_rad)    \
  X(use_doppler) X(init_min_epochs) X(init_span_s) X(init_min_distance_m) X(reinit_outage_s)  \
  X(pose_coupling) X(window_gauge_prior) X(window_frame_prior_m) X(window_frame_prior_rad)   \
  X(anchor_rw_h_m) X(anchor_rw_v_m) X(yaw_rw_rad) X(innovation_sigmas)                         \
  X(use_window_innovation) X(window_pred_sigma_m)                                              \
  X(reinit_gated_epochs) X(degraded_min_sats)

}  // namespace

void loadGnssFusionOptions(StrictMap& m, GnssFusionOptions& o) {
#define GF_GET(member) m.get(#member, o.member);
  GF_GNSS_SCALARS(GF_GET)
#undef GF_GET
  if (m.has("antenna_in_imu_m")) o.antenna_in_imu_m = m.getVector("antenna_in_imu_m", 3);
  auto positive = [&](const char* key, double v) {
    if (!(v > 0)) m.fail(m.node(), std::string("key '") + m.keyPath(key) + "': must be > 0");
  };
  positive("pr_sigma_m", o.pr_sigma_m);
  positive("dopp_sigma_mps", o.dopp_sigma_mps);
  positive("huber_pr", o.huber_pr);
  positive("clock_bias_rw_m", o.clock_bias_rw_m);
  positive("clock_drift_rw_mps", o.clock_drift_rw_mps);
  positive("anchor_prior_m", o.anchor_prior_m);
  positive("yaw_prior_rad", o.yaw_prior_rad);
  positive("init_span_s", o.init_span_s);
  positive("anchor_rw_h_m", o.anchor_rw_h_m);
  positive("anchor_rw_v_m", o.anchor_rw_v_m);
  positive("yaw_rw_rad", o.yaw_rw_rad);
  positive("innovation_sigmas", o.innovation_sigmas);
  positive("window_frame_prior_m", o.window_frame_prior_m);
  positive("window_frame_prior_rad", o.window_frame_prior_rad);
  positive("window_pred_sigma_m", o.window_pred_sigma_m);
  if (o.elevation_mask_deg < -90 || o.elevation_mask_deg > 90)
    m.fail(m.node(), "key '" + m.keyPath("elevation_mask_deg") + "': must be in [-90, 90]");
  if (o.degraded_min_sats < 1)
    m.fail(m.node(), "key '" + m.keyPath("degraded_min_sats") + "': must be >= 1");
  if (o.init_min_epochs < 2)
    m.fail(m.node(), "key '" + m.keyPath("init_min_epochs") + "': must be >= 2");
}

nlohmann::json toJson(const GnssFusionOptions& o) {
  nlohmann::json j;
#define GF_PUT(member) j[#member] = o.member;
  GF_GNSS_SCALARS(GF_PUT)
#undef GF_PUT
  j["antenna_in_imu_m"] = o.antenna_in_imu_m;
  return j;
}

}  // namespace gf
