// Estimator corner-case steps: wheel-dynamic initialization and the per-frame monitors of the
// newest interval (wheel anomaly, motion classifier -> ZUPT flags). The monitors only set flags
// on the frames; problem_builder / marginalizer turn them into factors (or drop factors).
#include <algorithm>
#include <cmath>

#include "estimator/backend/estimator.hpp"
#include "estimator/init/wheel_dynamic_init.hpp"
#include "estimator/monitors/consistency_check.hpp"
#include "estimator/monitors/depth_validation.hpp"
#include "estimator/monitors/visual_evidence.hpp"
#include "estimator/monitors/wheel_anomaly.hpp"

namespace gf {

void Estimator::dropWheel(Frame& f) {
  f.wheel.reset();
  f.wheel_dropped = true;
}

namespace {

// Start of the monitors' horizon (wheel_anomaly.hpp). While stationary it starts at the stop
// (lowspeed quick: the braking velocity and parallax made a false carpet alarm 0.2 s into a
// stop, 0.0284 m against 0.028 m, and ended the ZUPT).
std::size_t horizonFrame(const Window& w, double horizon_s, TimeNs still_since) {
  std::vector<TimeNs> t(w.size());
  for (std::size_t k = 0; k < w.size(); ++k) t[k] = w[k].t_ns;
  return horizonStart(t, horizon_s, still_since);
}

// Intervals a+1..n-1 of the anomaly horizon, oldest first. wheel_of(k) gives the wheel relative
// pose of frame k's interval (false when there is none: the horizon then starts after it).
template <class WheelOf>
std::size_t horizonIntervals(const Window& w, std::size_t a, WheelOf wheel_of,
                             std::vector<AnomalyInterval>* iv) {
  std::vector<AnomalyInterval> rev;
  std::size_t k = w.size() - 1;
  for (; k > a; --k) {
    AnomalyInterval x;
    x.imu = w[k].imu.get();
    if (!x.imu || x.imu->sumDt() <= 0 || !wheel_of(k, &x.wheel_delta)) break;
    rev.push_back(x);
  }
  iv->assign(rev.rbegin(), rev.rend());
  return k;
}

WheelAnomalyHorizonOptions horizonOptions(const EstimatorOptions& opt, bool carpet_like) {
  WheelAnomalyHorizonOptions o;
  o.threshold_m = opt.wheel_anomaly_m;
  o.ref_interval_s = opt.wheel_anomaly_ref_dt_s;
  o.excess_mps = carpet_like ? opt.wheel_anomaly_excess_still_mps : opt.wheel_anomaly_excess_mps;
  o.min_last_m = carpet_like ? 0.5 * opt.wheel_anomaly_min_last_m : opt.wheel_anomaly_min_last_m;
  return o;
}

nlohmann::json anomalyStats(const WheelAnomalyHorizonCheck& h) {
  return {{"anomaly_last_m", h.last.diff_m}, {"anomaly_last_thr_m", h.last.threshold_m},
          {"anomaly_horizon_m", h.horizon_diff_m}, {"anomaly_horizon_thr_m", h.horizon_threshold_m},
          {"anomaly_horizon_s", h.horizon_s}};
}

nlohmann::json anomalyEvent(const WheelAnomalyHorizonCheck& h, double dt_s) {
  const bool by_horizon = !h.last.anomaly;
  return {{"value", by_horizon ? h.horizon_diff_m : h.last.diff_m},
          {"threshold", by_horizon ? h.horizon_threshold_m : h.last.threshold_m},
          {"by", by_horizon ? "horizon" : "interval"}, {"dt_s", dt_s}, {"horizon_s", h.horizon_s},
          {"wheel_m", h.last.dp_wheel.norm()}, {"imu_m", h.last.dp_imu.norm()}};
}

void dropWheelOf(Frame& f) {
  f.wheel.reset();
  f.wheel_dropped = true;
}

// Wheel anomaly of the newest interval (horizon check): drops the flagged wheel factors, fills
// *stats (per-frame statistics) and, when flagged, *event. Returns whether it was flagged.
template <class WheelOf>
bool anomalyStep(Window& w, const EstimatorOptions& opt, const Eigen::Vector3d& g_w, const Pose& T_i_o,
                 std::size_t horizon, bool carpet_like, WheelOf wheel_of, nlohmann::json* stats,
                 nlohmann::json* event) {
  const std::size_t n = w.size();
  std::vector<AnomalyInterval> iv;
  const std::size_t a = horizonIntervals(w, horizon, wheel_of, &iv);
  if (iv.empty()) return false;
  const WheelAnomalyHorizonCheck h =
      checkWheelAnomalyHorizon(w[a].T_w_i().q, w[a].v(), g_w, iv, T_i_o, horizonOptions(opt, carpet_like));
  *stats = anomalyStats(h);
  if (!h.anomaly) return false;
  *event = anomalyEvent(h, w.back().imu->sumDt());
  dropWheelOf(w.back());
  // Found over the horizon only: the body moved while the wheels did not (carpet pull), so
  // the horizon's intervals were not still whatever the 2-of-3 vote said then.
  if (!h.last.anomaly)
    for (std::size_t k = a + 1; k < n; ++k) {
      w[k].zero_velocity = w[k].still_interval = false;
      if (w[k].wheel) dropWheelOf(w[k]);
    }
  return true;
}

// Median |gyro| (rad/s) of the window's IMU samples at or after t_from; -1 when none.
double medianGyro(const Window& w, TimeNs t_from) {
  std::vector<double> g;
  for (std::size_t k = 1; k < w.size(); ++k)
    for (const ImuSample& s : w[k].imu_raw)
      if (s.t_ns >= t_from) g.push_back(s.gyro.norm());
  if (g.empty()) return -1;
  std::nth_element(g.begin(), g.begin() + static_cast<std::ptrdiff_t>(g.size() / 2), g.end());
  return g[g.size() / 2];
}

}  // namespace

void Estimator::monitorNewest() {
  const std::size_t n = window_.size();
  if (n < 2) return;
  Frame& i = window_[n - 2];
  Frame& j = window_.back();
  nlohmann::json stats = nlohmann::json::object(), ev;
  auto wheel_of = [this](std::size_t k, Pose* delta) {
    const Frame& f = window_[k];
    std::shared_ptr<WheelPreintegration> w = f.wheel;
    if (!w) w = makeWheel(f.wheel_raw, f.imu_raw, window_[k - 1].bg());
    if (w) *delta = Pose(w->deltaQ(), w->deltaP());
    return w != nullptr;
  };
  // Visual evidence over the monitors' horizon (slow drags move < 0.5 px per frame).
  const std::size_t hk = horizonFrame(window_, opt_.wheel_anomaly_horizon_s,
                                      stationary_ && opt_.still_horizon ? still_since_ns_ : -1);
  const Frame& h = window_[hk];
  const ParallaxStats par = visualParallax(fm_, h.id, j.id, opt_.min_depth_m, opt_.max_depth_m);
  // Vision sees motion while the wheels stand still: the carpet signature, checked tighter.
  const bool carpet_like = par.n >= motion_opt_.min_parallax_features &&
                           par.median_px >= motion_opt_.parallax_px &&
                           wheelDisplacement(j.wheel_raw) < motion_opt_.wheel_disp_m;
  const bool anomaly = opt_.use_wheel_anomaly && j.wheel && j.imu &&
                       anomalyStep(window_, opt_, ctx_.g_w, calib_.T_i_o, hk, carpet_like, wheel_of, &stats, &ev);
  if (anomaly) emit(j.t_ns, "wheel_anomaly", ev);
  if (!opt_.use_zupt) return;
  // A wheel flagged anomalous has no say in the stillness vote (ZUPT never overrides the
  // anomaly): IMU and vision decide, both must agree.
  static const std::vector<WheelSample> kNoWheel;
  MotionVotes m = classifyMotion(j.imu_raw, i.bg(), anomaly ? kNoWheel : j.wheel_raw,
                                 par.median_px, par.n, motion_opt_);
  // stillInterval: no stillness from the GLRT alone with the wheel excluded (slope1: a false
  // ZUPT held the robot rolling downhill), but raw IMU + wheels at rest without vision count
  // (motionblur3 full with the bias prior: 12 s of slip, then parked with v = 1.3 m/s flagged
  // every frame, the wheel never readmitted).
  const MotionVotes raw =
      anomaly ? classifyMotion(j.imu_raw, i.bg(), j.wheel_raw, par.median_px, par.n, motion_opt_) : m;
  const bool still_now = stillInterval(m, raw, anomaly);
  if (still_now && !m.stationary) m = raw;  // the event shows the votes that decided
  // Debounce: enter after zupt_min_frames consecutive still intervals, leave at the first
  // moving one (a false ZUPT on a slowly moving robot costs more than a late one).
  still_count_ = still_now ? still_count_ + 1 : 0;
  const bool state = still_now && (stationary_ || still_count_ >= opt_.zupt_min_frames);
  nlohmann::json d = m.toJson();
  if (state != stationary_) {
    stationary_ = state;
    if (state) still_since_ns_ = j.t_ns;
    d["consecutive"] = still_count_;
    emit(j.t_ns, stationary_ ? "stationary_start" : "stationary_end", d);
  }
  d.update(stats);
  d["wheel_anomaly"] = anomaly;
  d["stationary"] = stationary_;
  emit(j.t_ns, "motion", d);
  j.zero_velocity = j.still_interval = stationary_;
  // Wheels turning while IMU and vision say still (suspended / lifted robot): the wheel lies.
  if (opt_.zupt_drop_wheel && stationary_ && m.has_wheel && !m.wheel_still && j.wheel) dropWheel(j);
}

void Estimator::rejectDynamic(const FrameFeatures& ff) {
  ConsistencyResult r;
  if (opt_.use_consistency_check) {
    ConsistencyOptions co;
    co.reproj_px = opt_.dynamic_reproj_px;
    co.median_k = opt_.dynamic_median_k;
    co.reproj_min_px = opt_.dynamic_reproj_min_px;
    co.err3d_m = opt_.dynamic_err3d_m;
    co.min_depth_m = opt_.min_depth_m;
    co.max_depth_m = opt_.max_depth_m;
    // Judge every landmark that can enter the solve (#7: with 3, the 2-observation landmarks
    // on walkers went into the solve unjudged; hall1 quick: 2.8 % -> 61 % of them removed).
    co.min_obs = opt_.min_obs_for_landmark;
    // Landmarks not initialised yet are judged from an RGB-D reading (#7, hall1 quick: people
    // 0.61 -> 0.64 with reproj 10 px; with 6 px 0.67, static 0.039 -> 0.046).
    co.judge_uninitialised = true;
    r = checkConsistency(fm_, window_.cameraPoses(calib_.T_i_c), co);
  }
  std::unordered_map<FrameId, TimeNs> frame_t;  // for the verdicts (evaluation only)
  for (std::size_t k = 0; k < window_.size(); ++k) frame_t[window_[k].id] = window_[k].t_ns;
  verdicts_ = consistencyVerdicts(fm_, r, window_.back().id, frame_t);
  for (int id : r.dynamic) fm_.landmarks().erase(id);
  const int n_dynamic = static_cast<int>(r.dynamic.size()), checked = r.checked;
  const double max_px = r.max_reproj_px, median_px = r.median_reproj_px;
  const double thr_px = r.checked > 0 ? r.threshold_px : opt_.dynamic_reproj_px;
  DepthValidationResult dv;
  if (opt_.use_depth_validation && opt_.use_depth) {
    DepthValidationOptions o;
    o.min_depth_m = opt_.min_depth_m;
    o.max_depth_m = opt_.max_depth_m;
    o.agree_sigmas = opt_.depth_agree_sigmas;
    o.depth_noise_k = opt_.depth_noise_k;
    o.depth_noise_c = opt_.depth_noise_c;
    o.min_parallax_deg = opt_.depth_min_parallax_deg;
    dv = validateDepths(fm_, window_.cameraPoses(calib_.T_i_c), o);
  }
  emit(ff.t_ns, "features",
       {{"tracked", ff.n_tracked}, {"new", ff.n_new}, {"rejected_flowback", ff.n_rejected_flowback},
        {"rejected_ransac", ff.n_rejected_ransac}, {"rejected_dynamic", n_dynamic},
        {"checked", checked}, {"max_reproj_px", max_px}, {"median_reproj_px", median_px}, {"threshold_px", thr_px},
        {"depth_validated", dv.validated}, {"depth_disagreed", dv.disagreed},
        {"depth_out_of_range", dv.out_of_range}});
}

void Estimator::noteImage(const FrameFeatures& ff) {
  // Tracks KLT followed into this frame (not those lost or leaving the image): kept ones plus
  // those flow-back or RANSAC dropped.
  const int handed = ff.n_tracked + ff.n_rejected_flowback + ff.n_rejected_ransac;
  image_quality_[ff.t_ns] = {ff.mean_intensity, handed > 0 ? static_cast<double>(ff.n_tracked) / handed : -1.0};
  const std::size_t keep = static_cast<std::size_t>(opt_.window_size) + 2;
  while (image_quality_.size() > keep) image_quality_.erase(image_quality_.begin());
}

double Estimator::meanUsable(int min_track) const {
  double sum = 0;
  for (std::size_t k = 0; k < window_.size(); ++k)
    sum += usableFeatures(fm_, window_[k].id, opt_.min_depth_m, opt_.max_depth_m, min_track);
  return window_.size() > 0 ? sum / static_cast<double>(window_.size()) : 0.0;
}

double Estimator::windowMean(double ImageQuality::*stat) const {
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < window_.size(); ++k) {
    auto it = image_quality_.find(window_[k].t_ns);
    if (it != image_quality_.end() && it->second.*stat >= 0) sum += it->second.*stat, ++n;
  }
  return n > 0 ? sum / n : -1.0;
}

bool Estimator::tryWheelDynamic() {
  if (!opt_.use_wheel_dynamic_init || !opt_.use_wheel) return false;
  const std::size_t n = window_.size();
  if (static_cast<int>(n) < opt_.init_wheel_min_frames) return false;
  // Feature availability: observations with a valid camera depth (RGB-D usable), mean per frame.
  const double feats = meanUsable(1);
  // Motion state: aggressive when the median angular rate over the window exceeds gamma (in
  // rad/s, not in GLRT units: blur and KLT failure depend on the physical rate, while the GLRT
  // scales with the IMU's noise and calls any turn "aggressive" on a precise IMU).
  // The window median lags a spin-up: the trailing init_aggressive_span_s judges it too.
  const TimeNs t_recent = window_.back().t_ns - static_cast<TimeNs>(opt_.init_aggressive_span_s * 1e9);
  const double gyr = medianGyro(window_, 0);
  const double gyr_recent = medianGyro(window_, t_recent);
  if (gyr < 0) return false;
  // Darkness: mean gray level over the window's images (unknown without images: not dark).
  const double lum = windowMean(&ImageQuality::intensity);
  const double waited = toSec(window_.back().t_ns - init_start_ns_);
  const bool few = feats < opt_.init_wheel_max_features;
  const bool aggressive = std::max(gyr, gyr_recent) > opt_.init_aggressive_gyr_radps;
  const bool dark = lum >= 0 && lum < opt_.init_dark_intensity;
  const double survival = windowSurvival();
  const bool unstable = survival >= 0 && survival < opt_.min_track_survival;
  if (!few && !aggressive && !dark && !unstable && waited < opt_.init_wheel_timeout_s) return false;
  std::vector<WheelInitInterval> iv;
  for (std::size_t k = 1; k < n; ++k) iv.push_back({window_[k].imu_raw, window_[k].wheel_raw});
  WheelDynamicInitOptions wo;
  wo.gravity = calib_.gravity;
  wo.min_distance_m = opt_.init_wheel_min_dist_m;
  const WheelDynamicInitResult r = wheelDynamicInit(iv, calib_.T_i_o, wheel_opt_, wo);
  if (!r.ok) return false;
  for (std::size_t k = 0; k < n; ++k) {
    Frame& f = window_[k];
    f.setPose(r.T_w_i[k]);
    f.v() = r.v_w[k];
    f.ba().setZero();
    f.bg() = r.bg;
    if (f.imu) f.imu->repropagate(Eigen::Vector3d::Zero(), r.bg);
    if (k > 0) f.wheel = makeWheel(f.wheel_raw, f.imu_raw, r.bg);
  }
  alignWorld();
  initialized_ = true;
  emitTyped(window_.back().t_ns, ev::Initialized{"wheel_dynamic", toSec(window_.back().t_ns - init_start_ns_)},
       {{"reason", aggressive ? "aggressive_motion" : few ? "few_features" : dark ? "dark_images"
                   : unstable ? "unstable_tracks" : "visual_timeout"},
        {"mean_usable_features", feats}, {"track_survival", survival},
        {"stable_usable", meanUsable(3)},  // the same, landmarks tracked over >= 3 window frames
        {"gyr_median_radps", gyr}, {"gyr_recent_radps", gyr_recent},
        {"mean_intensity", lum},
        {"distance_m", r.distance_m}, {"tilt_deg", r.tilt_deg}, {"gravity_norm", r.gravity_norm},
        {"bg", {r.bg.x(), r.bg.y(), r.bg.z()}}});
  return true;
}

}  // namespace gf
