#include "estimator/monitors/wheel_anomaly.hpp"

#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

namespace gf {
namespace {

// Straight, level, constant-speed motion (v_true along IMU x) over n image intervals of 1/15 s;
// the wheel reports v_wheel. Returns the check.
WheelAnomalyCheck straight(double v_true, double v_wheel, int n_intervals, const Pose& T_i_o) {
  const Eigen::Vector3d f(0, 0, 9.81), w0 = Eigen::Vector3d::Zero();
  ImuPreintegration imu(f, w0, w0, w0, ImuNoise{});
  const int steps = 13 * n_intervals;
  const double dt = n_intervals / 15.0 / steps;
  for (int k = 0; k < steps; ++k) imu.push(dt, f, w0);
  WheelPreintegrationOptions wo;
  WheelSample s;
  s.v_mps = v_wheel;
  WheelPreintegration wheel(s, wo);
  const int wsteps = 2 * n_intervals;
  for (int k = 1; k <= wsteps; ++k) {
    s.t_ns = toNs(k * (n_intervals / 15.0) / wsteps);
    wheel.push(s);
  }
  return checkWheelAnomaly(Eigen::Quaterniond::Identity(), Eigen::Vector3d(v_true, 0, 0),
                           Eigen::Vector3d(0, 0, -9.81), imu, wheel, T_i_o, WheelAnomalyOptions{});
}

TEST(WheelAnomaly, ConsistentWheelPassesSlipIsFlagged) {
  const Pose T_i_o(Eigen::Quaterniond::Identity(), Eigen::Vector3d(-0.05, 0, -0.1));
  const WheelAnomalyCheck ok = straight(0.5, 0.5, 1, T_i_o);
  const WheelAnomalyCheck slip = straight(0.5, 0.8, 1, T_i_o);   // 0.02 m over 1/15 s
  const WheelAnomalyCheck stuck = straight(0.5, 0.0, 1, T_i_o);  // carpet pulled / blocked
  std::printf("wheel anomaly: consistent %.4f m, slip %.4f m, stuck %.4f m (threshold %.3f m)\n",
              ok.diff_m, slip.diff_m, stuck.diff_m, ok.threshold_m);
  EXPECT_LT(ok.diff_m, 1e-6);
  EXPECT_FALSE(ok.anomaly);
  EXPECT_NEAR(slip.diff_m, 0.02, 1e-6);
  EXPECT_TRUE(slip.anomaly);
  EXPECT_TRUE(stuck.anomaly);
  EXPECT_NEAR(ok.dp_imu.x(), 0.5 / 15, 1e-6);
}

TEST(WheelAnomaly, ThresholdScalesWithLongerIntervals) {
  const Pose T_i_o;
  // 0.15 m/s excess over two intervals = 0.02 m: above 0.015 m but below the scaled 0.03 m
  const WheelAnomalyCheck c = straight(0.5, 0.65, 2, T_i_o);
  EXPECT_NEAR(c.threshold_m, 0.03, 1e-6);
  EXPECT_NEAR(c.diff_m, 0.02, 1e-6);
  EXPECT_FALSE(c.anomaly);
}


// Horizon check: a drag accelerating the body at 0.3 m/s^2 from rest under still wheels (carpet
// pull onset) is invisible per interval (< 0.015 m) but flagged over the horizon; the same
// motion reported by the wheels is not.
struct DragHorizon {
  std::vector<ImuPreintegration> imu;
  std::vector<AnomalyInterval> iv;
};

DragHorizon drag(int n_intervals, double acc, bool wheel_follows) {
  DragHorizon d;
  const Eigen::Vector3d f(acc, 0, 9.81), w0 = Eigen::Vector3d::Zero();
  const double dt = 1.0 / 15, h = dt / 13;
  d.imu.reserve(n_intervals);
  for (int k = 0; k < n_intervals; ++k) {
    d.imu.emplace_back(f, w0, w0, w0, ImuNoise{});
    for (int s = 0; s < 13; ++s) d.imu.back().push(h, f, w0);
  }
  for (int k = 0; k < n_intervals; ++k) {
    AnomalyInterval x;
    x.imu = &d.imu[k];
    const double v0 = acc * k * dt;
    if (wheel_follows) x.wheel_delta.p = Eigen::Vector3d(v0 * dt + 0.5 * acc * dt * dt, 0, 0);
    d.iv.push_back(x);
  }
  return d;
}

TEST(WheelAnomaly, HorizonFlagsADragThatNoSingleIntervalShows) {
  const Pose T_i_o;
  const Eigen::Vector3d g(0, 0, -9.81), v0 = Eigen::Vector3d::Zero();
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  WheelAnomalyHorizonOptions o;  // excess 0.015 m/s (carpet signature)
  const DragHorizon stuck = drag(8, 0.3, false), ok = drag(8, 0.3, true);
  const WheelAnomalyHorizonCheck a = checkWheelAnomalyHorizon(q, v0, g, stuck.iv, T_i_o, o);
  const WheelAnomalyHorizonCheck b = checkWheelAnomalyHorizon(q, v0, g, ok.iv, T_i_o, o);
  std::printf("drag horizon %.3f s: mismatch %.4f m (thr %.4f m), newest interval %.4f m; consistent %.5f m\n",
              a.horizon_s, a.horizon_diff_m, a.horizon_threshold_m, a.last.diff_m, b.horizon_diff_m);
  EXPECT_NEAR(a.horizon_diff_m, 0.5 * 0.3 * a.horizon_s * a.horizon_s, 1e-3);
  EXPECT_FALSE(a.last.anomaly);  // one interval alone stays below epsilon
  EXPECT_TRUE(a.anomaly);
  EXPECT_LT(b.horizon_diff_m, 1e-3);
  EXPECT_FALSE(b.anomaly);
  // A mismatch that ended earlier in the horizon (velocity right again) does not flag: the
  // wheels now agree with the IMU-propagated velocity over the newest interval.
  DragHorizon ended = drag(8, 0.3, true);
  ended.iv[0].wheel_delta.p.x() += 0.04;  // slip 0.04 m in the oldest interval only
  const WheelAnomalyHorizonCheck c = checkWheelAnomalyHorizon(q, v0, g, ended.iv, T_i_o, o);
  EXPECT_GT(c.horizon_diff_m, c.horizon_threshold_m);
  EXPECT_FALSE(c.anomaly);
}

TEST(WheelAnomaly, HorizonStartsAtTheStopWhileStationary) {
  std::vector<TimeNs> t;  // 15 Hz frames over 2 s
  for (int k = 0; k <= 30; ++k) t.push_back(toNs(k / 15.0));
  // 0.5 s horizon: the newest frame at least 0.5 s back (t[22] = 1.467 s, 0.533 s before 2 s).
  EXPECT_EQ(horizonStart(t, 0.5), 22u);
  // Stationary since t[27]: the horizon starts there, not before it.
  EXPECT_EQ(horizonStart(t, 0.5, t[27]), 27u);
  // Stationary since before the horizon: unchanged.
  EXPECT_EQ(horizonStart(t, 0.5, t[10]), 22u);
  // Stationary since the previous frame: the newest interval alone, never the newest frame.
  EXPECT_EQ(horizonStart(t, 0.5, t[29]), 29u);
  EXPECT_EQ(horizonStart(t, 0.5, t[30]), 29u);
  // A long merged interval while parked: never more than 4 horizons back.
  const std::vector<TimeNs> merged{toNs(0.0), toNs(5.0), toNs(5.1)};
  EXPECT_EQ(horizonStart(merged, 0.5), 1u);
}

}  // namespace
}  // namespace gf
