// Synthetic ground-robot scene for back-end tests (no simulator, no images): random 3-D points
// on a ring of "walls", a body moving on a 2 m radius circle (optionally still at the start),
// analytic IMU (200 Hz), wheel (25 Hz) and feature tracks of projected points (15 Hz) with
// seeded noise, fed to the real Estimator through feedFeatures().
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <type_traits>
#include <vector>

#include <Eigen/Dense>

#include "estimator/backend/estimator.hpp"

namespace gf::test {

struct SceneOptions {
  double duration_s = 12.0;
  double still_s = 0.0;        // robot still at the start, s
  double ramp_s = 1.0;         // speed ramp after standing still, s
  double radius_m = 2.0;
  double speed_mps = 0.5;
  double pixel_noise = 0.3;    // px
  double depth_noise = 0.005;  // m
  double acc_noise = 0.01;     // m/s^2 per sample
  double gyr_noise = 0.001;    // rad/s per sample
  double wheel_v_noise = 0.005;  // m/s
  double wheel_w_noise = 0.005;  // rad/s
  double blackout_t0 = -1, blackout_t1 = -1;  // no features in [t0, t1), s
  double stop_t0 = -1, stop_t1 = -1;  // robot halts in [t0, t1) (decelerates over ramp_s
                                      // before t0, accelerates over ramp_s after t1), s
  double wheel_fault_t0 = -1, wheel_fault_t1 = -1;  // wheel reports v + wheel_fault_mps
  double wheel_fault_mps = 0.0;       // (spinning / slipping wheels), m/s
  // Tracks are image noise in [t0, t1) (a textureless wall): each tracked feature slides by a
  // random step of junk_step_px per frame, and the tracker reports as many flow-back
  // rejections as it kept tracks (survival 0.5).
  double junk_t0 = -1, junk_t1 = -1;
  double junk_step_px = 2.0;
  int n_points = 1500;
  int n_dynamic = 0;                 // extra points moving at dynamic_speed_mps (people)
  double dynamic_speed_mps = 1.0;    // along world y, m/s
  std::uint64_t seed = 7;
};

inline Calibration sceneCalibration() {
  Calibration c;
  c.cam.width = 640;
  c.cam.height = 480;
  c.cam.fx = c.cam.fy = 600;
  c.cam.cx = 319.5;
  c.cam.cy = 239.5;
  c.cam.depth_max_m = 8.0;
  Eigen::Matrix3d R_i_c;
  R_i_c << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // optical z = IMU x, optical x = -IMU y
  c.T_i_c = Pose(Eigen::Quaterniond(R_i_c), Eigen::Vector3d(0.1, 0.0, 0.2));
  c.T_b_i = Pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.05, 0.0, 0.1));
  c.T_i_o = c.T_b_i.inverse();
  c.acc_n = 0.01 / std::sqrt(200.0) * 2;  // consistent with the per-sample noise above
  c.gyr_n = 0.001 / std::sqrt(200.0) * 2;
  c.wheel_v_n = 0.01;
  c.wheel_w_n = 0.01;
  return c;
}

class Scene {
 public:
  explicit Scene(const SceneOptions& o) : o_(o), calib_(sceneCalibration()), rng_(o.seed) {
    std::uniform_real_distribution<double> ang(0, 2 * M_PI), rad(3.5, 6.0), z(-0.3, 2.0);
    for (int k = 0; k < o.n_points; ++k) {
      const double a = ang(rng_), r = rad(rng_);
      pts_.emplace_back(r * std::cos(a), 2.0 + r * std::sin(a), z(rng_));
    }
    for (int k = 0; k < o.n_dynamic; ++k) {  // a crowd in front of the start, walking sideways
      std::uniform_real_distribution<double> dx(2.0, 3.5), dy(-1.5, 1.5);
      pts_.emplace_back(dx(rng_), dy(rng_), z(rng_));
    }
  }
  /// Position of point k at time t (the last n_dynamic points move along world y), m.
  Eigen::Vector3d pointAt(int k, double t) const {
    Eigen::Vector3d P = pts_[static_cast<std::size_t>(k)];
    if (k >= o_.n_points) P.y() += o_.dynamic_speed_mps * t;
    return P;
  }
  bool isDynamic(int id) const { return id >= o_.n_points; }
  const Calibration& calib() const { return calib_; }
  const std::vector<Eigen::Vector3d>& points() const { return pts_; }

  /// Arc length travelled at t, m.
  double arc(double t) const {
    if (o_.stop_t0 >= 0) return arcWithStop(t);
    if (t <= o_.still_s) return 0;
    const double u = t - o_.still_s;
    if (o_.still_s <= 0) return o_.speed_mps * u;
    if (u < o_.ramp_s) {  // speed = v * smoothstep(u / ramp): integral
      const double x = u / o_.ramp_s;
      return o_.speed_mps * o_.ramp_s * (x * x * x - 0.5 * x * x * x * x);
    }
    return o_.speed_mps * (0.5 * o_.ramp_s + (u - o_.ramp_s));
  }
  /// Speed factor profile 0 | up | 1 | down | 0 | up | 1 (smoothstep ramps), integrated.
  double arcWithStop(double t) const {
    const double r = o_.ramp_s;
    auto up = [r](double x) { return r * (x * x * x - 0.5 * x * x * x * x); };  // int S, x in [0,1]
    auto seg = [&](double a, double b, int kind) {  // integral over [a, min(t, b)]
      if (t <= a) return 0.0;
      const double e = std::min(t, b);
      if (kind == 0) return 0.0;
      if (kind == 2) return e - a;
      const double x = (e - a) / r;
      return kind == 1 ? up(x) : r * x - up(x);
    };
    const double s0 = std::max(o_.still_s, 0.0);
    double d = 0;
    if (s0 > 0) d += seg(s0, s0 + r, 1) + seg(s0 + r, o_.stop_t0 - r, 2);
    else d += seg(0, o_.stop_t0 - r, 2);
    d += seg(o_.stop_t0 - r, o_.stop_t0, 3) + seg(o_.stop_t1, o_.stop_t1 + r, 1) + seg(o_.stop_t1 + r, 1e9, 2);
    return o_.speed_mps * d;
  }
  Pose T_w_b(double t) const {
    const double th = arc(t) / o_.radius_m;
    return Pose(Eigen::Quaterniond(Eigen::AngleAxisd(th, Eigen::Vector3d::UnitZ())),
                Eigen::Vector3d(o_.radius_m * std::sin(th), o_.radius_m * (1 - std::cos(th)), 0));
  }
  Pose T_w_i(double t) const { return T_w_b(t) * calib_.T_b_i; }

  ImuSample imu(double t) {
    const double h = 1e-3;
    const Pose Tm = T_w_i(t - h), T0 = T_w_i(t), Tp = T_w_i(t + h);
    const Eigen::Vector3d a = (Tp.p - 2 * T0.p + Tm.p) / (h * h);
    const Eigen::Vector3d w = logSO3(Tm.q.conjugate() * Tp.q) / (2 * h);
    std::normal_distribution<double> na(0, o_.acc_noise), ng(0, o_.gyr_noise);
    ImuSample s;
    s.t_ns = toNs(t);
    s.acc = T0.q.conjugate() * (a - Eigen::Vector3d(0, 0, -9.81)) + Eigen::Vector3d(na(rng_), na(rng_), na(rng_));
    s.gyro = w + Eigen::Vector3d(ng(rng_), ng(rng_), ng(rng_)) + Eigen::Vector3d(0.002, -0.001, 0.003);
    return s;
  }
  WheelSample wheel(double t) {
    const double h = 1e-3;
    std::normal_distribution<double> nv(0, o_.wheel_v_noise), nw(0, o_.wheel_w_noise);
    WheelSample s;
    s.t_ns = toNs(t);
    s.v_mps = (arc(t + h) - arc(t - h)) / (2 * h) + nv(rng_);
    s.omega_radps = s.v_mps / o_.radius_m + nw(rng_);
    if (t >= o_.wheel_fault_t0 && t < o_.wheel_fault_t1) s.v_mps += o_.wheel_fault_mps;
    return s;
  }
  FrameFeatures features(double t) {
    FrameFeatures ff;
    ff.t_ns = toNs(t);
    if (t >= o_.blackout_t0 && t < o_.blackout_t1) {
      live_.clear();
      return ff;
    }
    const Pose T_c_w = (T_w_i(t) * calib_.T_i_c).inverse();
    std::normal_distribution<double> npx(0, o_.pixel_noise), nd(0, o_.depth_noise);
    std::vector<int> visible;
    for (int k = 0; k < static_cast<int>(pts_.size()); ++k) {
      const Eigen::Vector3d P = T_c_w * pointAt(k, t);
      if (P.z() < 0.3 || P.z() > 7.5) continue;
      const double u = 600 * P.x() / P.z() + 319.5, v = 600 * P.y() / P.z() + 239.5;
      if (u < 2 || u > 637 || v < 2 || v > 477) continue;
      visible.push_back(k);
    }
    std::set<int> keep;
    for (int k : visible) if (live_.count(k)) keep.insert(k);  // tracked ones first
    std::vector<int> fresh;
    for (int k : visible) if (!live_.count(k)) fresh.push_back(k);
    std::shuffle(fresh.begin(), fresh.end(), rng_);
    for (int k : fresh) if (keep.size() < 150) keep.insert(k);
    std::map<int, int> age;
    const bool junk = t >= o_.junk_t0 && t < o_.junk_t1;
    if (!junk) slide_.clear();
    std::normal_distribution<double> nstep(0, o_.junk_step_px);
    for (int k : keep) {
      const Eigen::Vector3d P = T_c_w * pointAt(k, t);
      FeatureObs f;
      f.id = k;
      f.age = live_.count(k) ? live_[k] + 1 : 1;
      age[k] = f.age;
      auto it = slide_.emplace(k, Eigen::Vector2d::Zero()).first;  // new in the junk: zero
      Eigen::Vector2d& s = it->second;
      if (!junk || f.age == 1) s.setZero();
      else s += Eigen::Vector2d(nstep(rng_), nstep(rng_));
      const double u = 600 * P.x() / P.z() + 319.5 + npx(rng_) + s.x(),
                   v = 600 * P.y() / P.z() + 239.5 + npx(rng_) + s.y();
      f.uv = cv::Point2f(static_cast<float>(u), static_cast<float>(v));
      f.xy1 = Eigen::Vector3d((u - 319.5) / 600, (v - 239.5) / 600, 1);
      f.depth_m = P.z() + nd(rng_);
      (f.age > 1 ? ff.n_tracked : ff.n_new)++;
      ff.features.push_back(f);
    }
    live_ = age;
    if (junk) ff.n_rejected_flowback = ff.n_tracked;
    return ff;
  }

  /// Feed the whole run to `est` in time order; calls `each_frame` after every image.
  /// With `image` set, images come from image(t) through feedFrame() (the real tracker).
  template <class F, class I = std::nullptr_t>
  void run(Estimator& est, F each_frame, I image = nullptr) {
    const TimeNs end = toNs(o_.duration_s);
    const TimeNs di = toNs(1.0 / 200), dw = toNs(1.0 / 25), dc = toNs(1.0 / 15);
    TimeNs ti = 0, tw = 0, tc = toNs(0.02);
    while (ti <= end) {
      const TimeNs t = std::min({ti, tw, tc});
      if (t == ti) { est.feedImu(imu(toSec(ti))); ti += di; }
      else if (t == tw) { est.feedWheel(wheel(toSec(tw))); tw += dw; }
      else {
        if constexpr (std::is_same_v<I, std::nullptr_t>) est.feedFeatures(features(toSec(tc)));
        else est.feedFrame(image(toSec(tc)));
        tc += dc;
        each_frame(toSec(tc - dc));
      }
    }
  }

 private:
  SceneOptions o_;
  Calibration calib_;
  std::mt19937_64 rng_;
  std::vector<Eigen::Vector3d> pts_;
  std::map<int, int> live_;  // id -> age of the previous frame's features
  std::map<int, Eigen::Vector2d> slide_;  // junk tracks: accumulated image offset, px
};

/// ATE RMSE (m) of an estimated T_w_b trajectory vs the scene truth, after SE(3) Umeyama.
inline double ate(const Scene& s, const std::vector<std::pair<TimeNs, Pose>>& traj) {
  if (traj.size() < 3) return 1e9;
  Eigen::Matrix3Xd est(3, traj.size()), gt(3, traj.size());
  for (std::size_t k = 0; k < traj.size(); ++k) {
    est.col(static_cast<Eigen::Index>(k)) = traj[k].second.p;
    gt.col(static_cast<Eigen::Index>(k)) = s.T_w_b(toSec(traj[k].first)).p;
  }
  const Eigen::Matrix4d T = Eigen::umeyama(est, gt, false);
  const Eigen::Matrix3Xd al = (T.topLeftCorner<3, 3>() * est).colwise() + T.topRightCorner<3, 1>();
  return std::sqrt((al - gt).colwise().squaredNorm().mean());
}

}  // namespace gf::test
