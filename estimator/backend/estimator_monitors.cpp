// Estimator corner-case steps: wheel-dynamic initialization and the per-frame monitors of the
// newest interval (wheel anomaly, motion classifier -> ZUPT flags). The monitors only set flags
// on the frames; problem_builder / marginalizer turn them into factors (or drop factors).
#include <cmath>

#include "estimator/backend/estimator.hpp"
#include "estimator/init/wheel_dynamic_init.hpp"
#include "estimator/monitors/consistency_check.hpp"
#include "estimator/monitors/depth_validation.hpp"
#include "estimator/monitors/wheel_anomaly.hpp"

namespace gf {

void Estimator::dropWheel(Frame& f) {
  f.wheel.reset();
  f.wheel_dropped = true;
}

void Estimator::monitorNewest() {
  const std::size_t n = window_.size();
  if (n < 2) return;
  Frame& i = window_[n - 2];
  Frame& j = window_.back();
  if (opt_.use_wheel_anomaly && j.wheel && j.imu) {
    WheelAnomalyOptions wo;
    wo.threshold_m = opt_.wheel_anomaly_m;
    wo.ref_interval_s = opt_.wheel_anomaly_ref_dt_s;
    const WheelAnomalyCheck c =
        checkWheelAnomaly(i.T_w_i().q, i.v(), ctx_.g_w, *j.imu, *j.wheel, calib_.T_i_o, wo);
    if (c.anomaly) {
      emit(j.t_ns, "wheel_anomaly",
           {{"value", c.diff_m}, {"threshold", c.threshold_m}, {"dt_s", j.imu->sumDt()},
            {"wheel_m", c.dp_wheel.norm()}, {"imu_m", c.dp_imu.norm()}});
      dropWheel(j);
    }
  }
  if (!opt_.use_zupt) return;
  int common = 0;
  const double par = 600.0 * fm_.meanParallax(i.id, j.id, &common);
  const MotionVotes m = classifyMotion(j.imu_raw, i.bg(), j.wheel_raw, par, common, motion_opt_);
  // Debounce: enter after zupt_min_frames consecutive still intervals, leave at the first
  // moving one (a false ZUPT on a slowly moving robot costs more than a late one).
  still_count_ = m.stationary ? still_count_ + 1 : 0;
  const bool state = m.stationary && (stationary_ || still_count_ >= opt_.zupt_min_frames);
  if (state != stationary_) {
    stationary_ = state;
    nlohmann::json d = m.toJson();
    d["consecutive"] = still_count_;
    emit(j.t_ns, stationary_ ? "stationary_start" : "stationary_end", d);
  }
  j.zero_velocity = j.still_interval = stationary_;
  // Wheels turning while IMU and vision say still (suspended / lifted robot): the wheel lies.
  if (stationary_ && m.has_wheel && !m.wheel_still && j.wheel) dropWheel(j);
}

void Estimator::rejectDynamic(const FrameFeatures& ff) {
  int n_dynamic = 0, checked = 0;
  double max_px = 0;
  if (opt_.use_consistency_check) {
    ConsistencyOptions co;
    co.reproj_px = opt_.dynamic_reproj_px;
    co.err3d_m = opt_.dynamic_err3d_m;
    co.min_depth_m = opt_.min_depth_m;
    co.max_depth_m = opt_.max_depth_m;
    const ConsistencyResult r = checkConsistency(fm_, window_.cameraPoses(calib_.T_i_c), co);
    for (int id : r.dynamic) fm_.landmarks().erase(id);
    n_dynamic = static_cast<int>(r.dynamic.size());
    checked = r.checked;
    max_px = r.max_reproj_px;
  }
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
        {"checked", checked}, {"max_reproj_px", max_px}, {"threshold_px", opt_.dynamic_reproj_px},
        {"depth_validated", dv.validated}, {"depth_disagreed", dv.disagreed},
        {"depth_out_of_range", dv.out_of_range}});
}

bool Estimator::tryWheelDynamic() {
  if (!opt_.use_wheel_dynamic_init || !opt_.use_wheel) return false;
  const std::size_t n = window_.size();
  if (static_cast<int>(n) < opt_.init_wheel_min_frames) return false;
  double feats = 0;
  for (std::size_t k = 0; k < n; ++k) feats += window_[k].n_features;
  feats /= static_cast<double>(n);
  const double waited = toSec(window_.back().t_ns - init_start_ns_);
  const bool few = feats < opt_.init_wheel_max_features;
  if (!few && waited < opt_.init_wheel_timeout_s) return false;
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
  emit(window_.back().t_ns, "initialized",
       {{"mode", "wheel_dynamic"}, {"time_s", toSec(window_.back().t_ns - init_start_ns_)},
        {"reason", few ? "few_features" : "visual_timeout"}, {"mean_features", feats},
        {"distance_m", r.distance_m}, {"tilt_deg", r.tilt_deg}, {"gravity_norm", r.gravity_norm},
        {"bg", {r.bg.x(), r.bg.y(), r.bg.z()}}});
  return true;
}

}  // namespace gf
