// Sensor outages: poses while the camera or the IMU is out, IMU gap detection, camera gaps.
//
//   camera out  no image for > camera_lost_periods nominal frame periods: `camera_lost`, then a
//               dead-reckoned pose (wheel speed + gyro yaw rate, from the newest optimized
//               state) at every wheel sample; the next image: `camera_recovered` (gap_s), and
//               after a gap > camera_gap_reset_s a `reset` (camera_gap) and re-initialization.
//   IMU out     an IMU sample gap > imu_gap_max_s: `imu_lost`; an image whose IMU interval has
//               such a gap is dropped and the window reset (imu_gap): its preintegration would
//               hold stale IMU values. Wheel-only dead reckoning (wheel yaw rate) meanwhile;
//               `imu_recovered` when samples flow again, then re-initialization.
//   after a reset, until re-initialized: dead reckoning from the last published pose, and the
//               new window is anchored at the dead-reckoned pose (alignWorld).
#include <algorithm>
#include <iterator>

#include "estimator/backend/estimator.hpp"

namespace gf {

void Estimator::noteFrameFed(TimeNs t) {
  if (fb_.last_frame_fed_ns >= 0 && t > fb_.last_frame_fed_ns) {
    const double dt = toSec(t - fb_.last_frame_fed_ns);
    if (fb_.frame_period_s <= 0) fb_.frame_period_s = dt;
    else if (dt < 2.0 * fb_.frame_period_s) fb_.frame_period_s = 0.9 * fb_.frame_period_s + 0.1 * dt;
  }
  fb_.last_frame_fed_ns = std::max(t, fb_.last_frame_fed_ns);
}

void Estimator::setImuLost(bool lost, TimeNs t) {
  if (lost == fb_.imu_lost) return;
  fb_.imu_lost = lost;
  const double last = imu_buf_.empty() ? -1.0 : toSec(imu_buf_.back().t_ns);
  emit(t, lost ? "imu_lost" : "imu_recovered", {{"last_imu_t", last}});
}

bool Estimator::imuCovers(TimeNs t0, TimeNs t1) const {
  if (imu_buf_.empty() || imu_buf_.back().t_ns < t1) return false;
  const TimeNs g = toNs(opt_.imu_gap_max_s);
  TimeNs prev = -1;
  for (const ImuSample& s : imu_buf_) {
    if (s.t_ns < t0) {
      prev = s.t_ns;
      continue;
    }
    if (s.t_ns - (prev >= 0 ? prev : t0) > g) return false;
    prev = s.t_ns;
    if (s.t_ns >= t1) break;
  }
  return true;
}

bool Estimator::dropForImuGap(const Pending& p) {
  // The first window frame needs no IMU interval, only a live IMU.
  const TimeNs t0 = window_.empty() ? p.t_ns : window_.back().t_ns;
  if (imuCovers(t0, p.t_ns)) {
    setImuLost(false, p.t_ns);
    return false;
  }
  // IMU live again but this interval spans the gap: already reported (no lost/recovered flap).
  if (imu_buf_.empty() || imu_buf_.back().t_ns < p.t_ns) setImuLost(true, p.t_ns);
  if (initialized_) {
    reset("imu_gap");
  } else {  // an init window with a broken IMU interval: start it again
    window_.clear();
    fm_.clear();
    init_start_ns_ = -1;
  }
  tracker_.reset();
  trimBuffers(p.t_ns);
  return true;
}

void Estimator::beforeFrame(TimeNs t) {
  if (!fb_.camera_lost) return;
  fb_.camera_lost = false;
  const double gap = window_.empty() ? 0.0 : toSec(t - window_.back().t_ns);
  emit(t, "camera_recovered", {{"gap_s", gap}});
  if (initialized_ && gap > opt_.camera_gap_reset_s) {
    reset("camera_gap");
    tracker_.reset();
  }
}

Pose Estimator::lastPublishedImuPose(TimeNs t, TimeNs* t_pose) const {
  auto it = fb_.propagated.upper_bound(t);
  const bool dr = it != fb_.propagated.begin();
  if (!online_.empty() && (!dr || online_.back().first >= std::prev(it)->first)) {
    *t_pose = online_.back().first;
    return online_.back().second * calib_.T_b_i;
  }
  const auto& e = dr ? *std::prev(it) : *fb_.propagated.begin();
  *t_pose = e.first;
  return e.second * calib_.T_b_i;
}

void Estimator::startDeadReckoning(TimeNs t_now) {
  Pose T_w_i;
  TimeNs t0 = 0;
  if (initialized_ && !window_.empty()) {
    T_w_i = window_.back().T_w_i();
    t0 = window_.back().t_ns;
    fb_.dr_bg = window_.back().bg();
  } else {
    T_w_i = lastPublishedImuPose(t_now, &t0);
  }
  WheelSample held = wheel_buf_.front();
  for (const WheelSample& w : wheel_buf_)
    if (w.t_ns <= t0) held = w;
  fb_.dr.start(t0, T_w_i, held);
  for (const WheelSample& w : wheel_buf_)  // catch up, publishing from the start state on
    if (w.t_ns > t0 && w.t_ns < t_now) {
      fb_.dr.push(w, deadReckoningYawRate(w));
      fb_.propagated[w.t_ns] = fb_.dr.T_w_i() * calib_.T_b_i.inverse();
    }
}

double Estimator::deadReckoningYawRate(const WheelSample& s) const {
  double w = s.omega_radps;
  if (!wheelYawRateFromImu(imu_buf_, s.t_ns, toNs(opt_.imu_gap_max_s), fb_.dr_bg, calib_.T_i_o.q, &w))
    w = s.omega_radps;
  return w;
}

void Estimator::watchTilt(const ImuSample& s) {
  const int change = fb_.tilt.push(s);
  if (change == 0) return;
  emit(s.t_ns, change > 0 ? "tipped_over" : "upright", {{"tilt_deg", fb_.tilt.tiltDeg()}});
  if (change > 0 && initialized_ && !window_.empty()) reset("tipped_over");
}

void Estimator::fallbackOnWheel(const WheelSample& s) {
  if (!opt_.dead_reckoning || (!initialized_ && online_.empty() && fb_.propagated.empty())) return;
  const bool imu_out = imu_buf_.empty() || s.t_ns - imu_buf_.back().t_ns > toNs(opt_.imu_gap_max_s);
  const bool cam_out = fb_.frame_period_s > 0 && fb_.last_frame_fed_ns >= 0 &&
                       toSec(s.t_ns - fb_.last_frame_fed_ns) > opt_.camera_lost_periods * fb_.frame_period_s;
  setImuLost(imu_out, s.t_ns);
  if (initialized_ && cam_out && !fb_.camera_lost) {
    fb_.camera_lost = true;
    emit(s.t_ns, "camera_lost", {{"last_frame_t", toSec(fb_.last_frame_fed_ns)}, {"period_s", fb_.frame_period_s}});
  }
  if (initialized_ && !cam_out && !imu_out) {
    fb_.dr.stop();
    return;
  }
  if (!fb_.dr.active()) startDeadReckoning(s.t_ns);
  WheelSample held = s;  // tipped over: the wheels turn in the air, the robot stays
  if (fb_.tilt.tipped()) held.v_mps = held.omega_radps = 0;
  fb_.dr.push(held, fb_.tilt.tipped() ? 0.0 : deadReckoningYawRate(s));
  const TimeNs t_published = initialized_ && !window_.empty() ? window_.back().t_ns : -1;
  if (s.t_ns > t_published) fb_.propagated[s.t_ns] = fb_.dr.T_w_i() * calib_.T_b_i.inverse();
}

}  // namespace gf
