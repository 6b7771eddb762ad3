// Motion classifier: is the robot standing still during the latest image interval(s)?
//
// Three independent votes, "stationary" when at least 2 of the available ones say still
// (Ground-Fusion); with only two sensors available both must agree, with one it decides alone:
//   G  IMU GLRT statistic (Skog et al. 2010, the angular-rate energy + acceleration-direction
//      test): G = (1/m) sum_k ( |a_k - g a_mean/|a_mean||^2 / sa^2 + |w_k - bg|^2 / sw^2 ),
//      sa, sw = per-sample white-noise stds (density * sqrt(rate)). At rest G ~ chi2(6)/1
//      averaged over m samples: mean 6 (minus the 1 dof absorbed by the mean direction).
//   W  wheel displacement |sum v dt| over the interval, m.
//   V  mean visual parallax of the features seen in both frames, px at focal 600.
// Threshold choice (defaults in MotionClassifierOptions): beta = 20 (3.3x the resting mean;
// with m = 13 samples per 15 Hz interval the resting std of G is ~1, so a false "moving" vote
// at rest is > 10 sigma away, while 0.2 m/s^2 of manoeuvring acceleration with sa = 0.17
// already gives ~1.4 + 6 per sample and turning at 0.1 rad/s with sw = 0.04 adds 6);
// eta = 1 mm per image interval (paper: per-frame wheel displacement < 1 mm);
// theta = 0.5 px (paper: mean parallax < 0.5 px).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "estimator/types/measurements.hpp"

namespace gf {

struct MotionClassifierOptions {
  double glrt_threshold = 20.0;       // beta, dimensionless (see above)
  double wheel_disp_m = 0.001;        // eta, m per image interval
  double parallax_px = 0.5;           // theta, px at focal 600
  int min_parallax_features = 10;     // fewer common features -> no visual vote
  double acc_sigma = 0.175;           // per-sample accelerometer std, m/s^2
  double gyr_sigma = 0.042;           // per-sample gyroscope std, rad/s
  double gravity = 9.81;              // m/s^2
};

/// The three statistics and the decision for one interval.
struct MotionVotes {
  double glrt = 0;          // G (dimensionless); +inf without IMU samples
  double wheel_m = 0;       // W, m (valid when has_wheel)
  double parallax_px = 0;   // V, px at focal 600 (valid when has_visual)
  int n_common = 0;         // features behind V
  bool has_wheel = false, has_visual = false;
  bool imu_still = false, wheel_still = false, visual_still = false;
  int votes = 0, available = 0;
  bool stationary = false;
  nlohmann::json toJson() const;
};

/// G over the samples (gyro bias bg removed). Needs >= 2 samples, else +inf.
double glrtStatistic(const std::vector<ImuSample>& imu, const Eigen::Vector3d& bg,
                     const MotionClassifierOptions& o);
/// |sum v dt| over consecutive wheel samples (trapezoid), m. 0 for < 2 samples.
double wheelDisplacement(const std::vector<WheelSample>& wheel);

/// Vote. wheel: samples of the interval (empty = no wheel vote); parallax_px / n_common from
/// the feature manager (n_common < min_parallax_features = no visual vote).
MotionVotes classifyMotion(const std::vector<ImuSample>& imu, const Eigen::Vector3d& bg,
                           const std::vector<WheelSample>& wheel, double parallax_px,
                           int n_common, const MotionClassifierOptions& o);

/// ZUPT decision for one interval. `m`: the votes with the wheel left out when the wheel-anomaly
/// test flagged it (`anomaly`); `raw`: the votes with every sensor.
/// - Normally m.stationary, but an anomalous wheel without visual evidence gives no stillness:
///   the GLRT alone cannot tell rest from a steady drive.
/// - Except when the raw IMU and the wheels both say "at rest" and vision has no evidence. The
///   anomaly then came from the velocity state (IMU translation = v dt), which nothing observes
///   without vision; trusting it would keep the wheel out and the drift running.
bool stillInterval(const MotionVotes& m, const MotionVotes& raw, bool anomaly);

}  // namespace gf
