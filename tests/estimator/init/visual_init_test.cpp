#include "estimator/init/visual_init.hpp"

#include <gtest/gtest.h>

#include "../backend/synthetic_scene.hpp"

namespace gf {
namespace {

// Visual (RGB-D PnP) initialization inside the real estimator on a moving start: metric
// poses, gyro bias, velocity and gravity must be right at the moment it reports success.
TEST(VisualInit, MovingStartGivesGravityVelocityAndBias) {
  test::SceneOptions so;
  so.duration_s = 1.5;
  test::Scene scene(so);
  EstimatorOptions o;
  o.max_solver_time_s = 10;
  Estimator est(o, scene.calib());
  bool checked = false;
  scene.run(est, [&](double t) {
    for (const Event& e : est.drainEvents()) {
      if (e.type != "initialized" || checked) continue;
      checked = true;
      EXPECT_EQ(e.as<ev::Initialized>()->mode, "visual");
      EXPECT_LT(e.as<ev::Initialized>()->time_s, 1.0);
      EXPECT_NEAR(e.detail["gravity_raw"].get<double>(), 9.81, 0.3);
      const Frame& f = est.newest();
      const Pose T_gt = scene.T_w_i(t);
      const Eigen::Vector3d z_est = f.T_w_i().q.conjugate() * Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d z_gt = T_gt.q.conjugate() * Eigen::Vector3d::UnitZ();
      const double deg = std::acos(std::min(1.0, z_est.dot(z_gt))) * 180 / M_PI;
      // Speed in the IMU frame (yaw-free comparison).
      const double h = 1e-3;
      const Eigen::Vector3d v_gt = (scene.T_w_i(t + h).p - scene.T_w_i(t - h).p) / (2 * h);
      const Eigen::Vector3d v_i_est = f.T_w_i().q.conjugate() * f.v();
      const Eigen::Vector3d v_i_gt = T_gt.q.conjugate() * v_gt;
      std::printf("visual init at %.2f s: gravity err %.3f deg, v err %.4f m/s, bg err %.5f rad/s\n",
                  toSec(e.t_ns), deg, (v_i_est - v_i_gt).norm(),
                  (f.bg() - Eigen::Vector3d(0.002, -0.001, 0.003)).norm());
      EXPECT_LT(deg, 0.5);
      EXPECT_LT((v_i_est - v_i_gt).norm(), 0.05);
      EXPECT_LT((f.bg() - Eigen::Vector3d(0.002, -0.001, 0.003)).norm(), 0.003);
    }
  });
  EXPECT_TRUE(checked);
}

}  // namespace
}  // namespace gf
