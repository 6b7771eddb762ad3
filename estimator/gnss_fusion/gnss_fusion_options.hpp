// Options of the tightly-coupled GNSS fusion (GVINS-style pseudorange + Doppler factors in the
// sliding window, global initialization, satellite screening, low-speed gating). Nested map
// `gnss:` of the estimator YAML; keys = member names, all optional. Off by default so that
// the estimator without GNSS behaves exactly as before.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gf {

class StrictMap;

struct GnssFusionOptions {
  bool enable = false;                  // use GnssEpoch measurements at all
  std::string nav_file;                 // RINEX nav file (absolute, or relative to the working
                                        // directory); "" = set by Estimator::setGnssNavigation
  std::vector<double> antenna_in_imu_m = {0, 0, 0};  // antenna position in the IMU frame, m
  // Coupling. false (default): the anchor filter (anchor_filter.hpp) estimates anchor, yaw and
  // receiver clocks from the raw pseudoranges/Dopplers at the local antenna states, and never
  // moves the local poses. true: pseudorange/Doppler factors on the window poses in the
  // sliding-window solve (GVINS-style). Measured (docs/gnss-checks.md, "Window coupling"):
  // better local ATE on open sky, worse near buildings and trees and with few satellites.
  bool pose_coupling = false;
  // pose_coupling: when the window factors start, a prior on window frame 0's position and yaw
  // (window_frame_prior_m, window_frame_prior_rad), carried by the marginalization. Until then
  // the estimator held the window's gauge by fixing it, so the window has no absolute prior of
  // its own. The global initialization's uncertainty is the anchor's prior (anchor_prior_m).
  bool window_gauge_prior = true;
  double window_frame_prior_m = 0.3;     // std of frame 0's position about its value, m
  double window_frame_prior_rad = 0.01;  // std of frame 0's yaw about its value, rad
  // --- screening (each with a switch) ---
  bool use_elevation_mask = true;
  double elevation_mask_deg = 30.0;     // deg (paper: 30)
  bool use_std_check = true;
  double max_pr_std_m = 2.0;            // receiver-reported pseudorange std above -> reject, m
  double max_dopp_std_hz = 2.0;         // receiver-reported Doppler std above -> reject, Hz
  bool use_track_check = true;
  int min_track_count = 5;              // tracked epochs (lock count) below -> reject
  bool use_cn0_check = true;
  double min_cn0_dbhz = 25.0;           // C/N0 below -> reject, dB-Hz
  bool use_residual_check = true;       // RAIM-like test against the current estimate
  double residual_max_m = 8.0;          // |pseudorange residual - robust clock| above -> NLOS, m
  double residual_sigmas = 5.0;         // ... or above this many modelled stds (the larger)
  // pose_coupling, after the initialization: each new epoch's pseudoranges are also tested
  // against the window's predicted antenna position and the clock predicted from the last
  // solve: innovation_sigmas * sqrt(sigma_pr^2 + window_pred_sigma_m^2 + clock growth since the
  // last solved clock). The anchor filter has its own innovation test.
  bool use_window_innovation = true;
  double window_pred_sigma_m = 1.0;     // 1-sigma of the predicted range (position + clock), m
  // --- gating ---
  bool use_lowspeed_gate = true;
  double lowspeed_mps = 0.3;            // horizontal speed at the epoch below -> not used, m/s
                                        // (pose_coupling: the window's mean speed, or the
                                        // speed at the epoch, interpolated)
  double degraded_after_s = 1.5;        // < degraded_min_sats available this long -> gnss_degraded, s
  int degraded_min_sats = 4;            // available satellites of a standalone fix (fewer:
                                        // degraded, still fused; gnss_fusion/degraded_monitor.hpp)
  // --- weights ---
  double pr_sigma_m = 1.0;              // zenith code std, m: sigma^2 = pr_std^2 + (s/sin el)^2
  double dopp_sigma_mps = 0.1;          // zenith range-rate std, m/s (same elevation model)
  double huber_pr = 1.0;                // Huber loss on whitened pseudorange residuals
  // Receiver clock noise: a TCXO (Brown & Hwang h0 = 2e-19, h-2 = 2e-20, the sim's model):
  // c * sqrt(h0 / 2) = 0.095 m/sqrt(s), c * sqrt(2 pi^2 h-2) = 0.19 m/s/sqrt(s).
  double clock_bias_rw_m = 0.1;         // bias-drift consistency std, m/sqrt(s)
  double clock_drift_rw_mps = 0.2;      // drift smoothness std, m/s/sqrt(s)
  // pose_coupling: prior on the anchor and yaw at the global initialization's result (m, rad).
  // 1.0 m / 0.05 rad (the anchor filter's initial std) measured better on tree, switch and
  // campus_fewsats, worse on campus_opensky and campus_lowspeed (docs/gnss-checks.md).
  double anchor_prior_m = 0.3;
  double yaw_prior_rad = 0.01;
  bool use_doppler = true;              // Doppler factors
  // --- anchor filter (pose_coupling = false) ---
  double anchor_rw_h_m = 0.03;          // horizontal anchor random walk, m / sqrt(m travelled)
  double anchor_rw_v_m = 0.01;          // vertical anchor random walk, m / sqrt(m travelled)
  double yaw_rw_rad = 0.002;            // yaw random walk, rad / sqrt(m travelled)
  double innovation_sigmas = 4.0;       // normalized innovation above -> satellite rejected
                                        // (also the window mode's innovation test)
  int reinit_gated_epochs = 3;          // epochs in a row with >= 4 satellites all rejected by
                                        // the innovation test -> re-initialization (diverged)
  // --- global initialization ---
  int init_min_epochs = 8;              // epochs with a local state and an SPP fix
  double init_span_s = 15.0;            // epochs of the last this many seconds are used, s
  double init_min_distance_m = 3.0;     // local travel over those epochs, m
  double reinit_outage_s = 30.0;        // no GNSS update this long -> re-initialization, s
};

/// Read the `gnss` map (strict, range-checked). Does not call m.finish().
void loadGnssFusionOptions(StrictMap& m, GnssFusionOptions& o);
nlohmann::json toJson(const GnssFusionOptions& o);

}  // namespace gf
