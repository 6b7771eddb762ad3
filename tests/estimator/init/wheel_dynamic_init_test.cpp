#include "estimator/init/wheel_dynamic_init.hpp"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../backend/synthetic_scene.hpp"

namespace gf {
namespace {

// Window of n frames at 15 Hz from t0 on the synthetic circle (IMU 200 Hz, wheel 25 Hz).
std::vector<WheelInitInterval> window(test::Scene& s, double t0, int n) {
  std::vector<WheelInitInterval> iv;
  const double dc = 1.0 / 15;
  WheelSample held = s.wheel(std::floor(t0 * 25) / 25);
  for (int k = 1; k < n; ++k) {
    const double a = t0 + (k - 1) * dc, b = t0 + k * dc;
    WheelInitInterval w;
    for (double t = std::ceil(a * 200) / 200; t <= b; t += 1.0 / 200) w.imu.push_back(s.imu(t));
    held.t_ns = toNs(a);
    w.wheel.push_back(held);
    for (double t = std::ceil(a * 25) / 25; t <= b; t += 1.0 / 25)
      if (t > a) w.wheel.push_back(held = s.wheel(t));
    WheelSample end = w.wheel.back();
    end.t_ns = toNs(b);
    w.wheel.push_back(end);
    iv.push_back(w);
  }
  return iv;
}

TEST(WheelDynamicInit, GravityBiasAndVelocityFromWheelAndGyro) {
  test::SceneOptions so;
  test::Scene scene(so);
  const double t0 = 1.0;
  const int n = 8;
  const auto iv = window(scene, t0, n);
  WheelPreintegrationOptions wo;
  const WheelDynamicInitResult r = wheelDynamicInit(iv, scene.calib().T_i_o, wo, WheelDynamicInitOptions{});
  ASSERT_TRUE(r.ok) << r.why;
  ASSERT_EQ(r.T_w_i.size(), static_cast<std::size_t>(n));
  // Compare relative to the first frame (world = first wheel frame, gravity aligned).
  const Pose T0 = scene.T_w_i(t0), Tn = scene.T_w_i(t0 + (n - 1) / 15.0);
  const Pose rel_gt = T0.inverse() * Tn, rel = r.T_w_i.front().inverse() * r.T_w_i.back();
  const Eigen::Vector3d z_est = r.T_w_i[3].q.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d z_gt = scene.T_w_i(t0 + 3 / 15.0).q.conjugate() * Eigen::Vector3d::UnitZ();
  const double tilt_err = std::acos(std::min(1.0, z_est.dot(z_gt))) * 180 / M_PI;
  const double v_err = (r.v_w.back().norm() - so.speed_mps);
  std::printf("wheel-dynamic init: tilt %.3f deg (err %.3f deg), |g| %.3f, bg (%.4f %.4f %.4f), "
              "rel. translation err %.4f m, speed err %.4f m/s\n", r.tilt_deg, tilt_err, r.gravity_norm,
              r.bg.x(), r.bg.y(), r.bg.z(), (rel.p - rel_gt.p).norm(), v_err);
  EXPECT_LT(tilt_err, 0.5);
  EXPECT_NEAR(r.bg.z(), 0.003, 0.003);
  EXPECT_LT((rel.p - rel_gt.p).norm(), 0.02);
  EXPECT_LT(std::abs(v_err), 0.02);
  EXPECT_NEAR(r.distance_m, so.speed_mps * (n - 1) / 15.0, 0.02);
}

TEST(WheelDynamicInit, RefusesWhenNotMoving) {
  test::SceneOptions so;
  so.still_s = 3.0;
  test::Scene scene(so);
  const WheelDynamicInitResult r =
      wheelDynamicInit(window(scene, 0.5, 8), scene.calib().T_i_o, WheelPreintegrationOptions{},
                       WheelDynamicInitOptions{});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.why, "not_moving");
  EXPECT_FALSE(wheelDynamicInit({}, Pose(), WheelPreintegrationOptions{}, WheelDynamicInitOptions{}).ok);
}

}  // namespace
}  // namespace gf
