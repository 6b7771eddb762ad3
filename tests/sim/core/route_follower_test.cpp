// Route follower on an ideal unicycle: reaches waypoints, waits, obeys ramps and overrides.
#include <cmath>

#include <gtest/gtest.h>

#include "sim/robot/route_follower.hpp"

namespace gf::sim {
namespace {

struct Unicycle {
  double x = 0, y = 0, yaw = 0;
  void step(const BodyCommand& c, double dt) {
    x += c.v_mps * std::cos(yaw) * dt;
    y += c.v_mps * std::sin(yaw) * dt;
    yaw += c.omega_radps * dt;
  }
};

RouteConfig square(double side) {
  RouteConfig r;
  r.waypoints = {{side, 0, 0.5, 0}, {side, side, 0.5, 0}, {0, side, 0.5, 0}, {0, 0, 0.5, 0}};
  return r;
}

TEST(RouteFollower, DrivesASquareAndFinishes) {
  RouteFollower f(square(2.0));
  Unicycle u;
  const double dt = 0.01;
  double max_off = 0;
  for (int k = 0; k < 6000 && !f.finished(); ++k) {
    u.step(f.update(k * dt, u.x, u.y, u.yaw, dt), dt);
    // distance to the square's outline
    const double dx = std::min(std::abs(u.x), std::abs(u.x - 2.0));
    const double dy = std::min(std::abs(u.y), std::abs(u.y - 2.0));
    max_off = std::max(max_off, std::min(dx, dy));
  }
  EXPECT_TRUE(f.finished());
  EXPECT_LT(std::hypot(u.x, u.y), 0.1);
  EXPECT_LT(max_off, 0.1);
}

TEST(RouteFollower, RampLimitsAcceleration) {
  RouteConfig r;
  r.waypoints = {{10, 0, 1.0, 0}};
  r.max_accel = 0.5;
  RouteFollower f(r);
  double prev = 0;
  for (int k = 0; k < 100; ++k) {
    const BodyCommand c = f.update(k * 0.01, k * 0.001, 0, 0, 0.01);
    EXPECT_LE(c.v_mps - prev, 0.5 * 0.01 + 1e-12);
    prev = c.v_mps;
  }
  EXPECT_NEAR(prev, 0.5, 1e-9);  // 1 s at 0.5 m/s^2
}

TEST(RouteFollower, WaitsAtStopWaypoint) {
  RouteConfig r;
  r.waypoints = {{1, 0, 0.5, 2.0}, {2, 0, 0.5, 0}};
  RouteFollower f(r);
  Unicycle u;
  const double dt = 0.01;
  int k = 0;
  for (; k < 2000 && f.targetIndex() == 0; ++k) u.step(f.update(k * dt, u.x, u.y, u.yaw, dt), dt);
  ASSERT_EQ(f.targetIndex(), 1u);
  const double x_at_stop = u.x;
  for (int j = 0; j < 150; ++j, ++k) u.step(f.update(k * dt, u.x, u.y, u.yaw, dt), dt);
  EXPECT_NEAR(u.x, x_at_stop, 0.01);  // still waiting after 1.5 s (the ramp-down is short)
  for (int j = 0; j < 400; ++j, ++k) u.step(f.update(k * dt, u.x, u.y, u.yaw, dt), dt);
  EXPECT_GT(u.x, x_at_stop + 0.3);    // moving again
}

TEST(RouteFollower, TimedCommandOverrides) {
  RouteConfig r = square(2.0);
  r.commands = {{1.0, 3.0, 0.2, 0.4}};
  r.max_accel = 10.0;
  RouteFollower f(r);
  BodyCommand c;
  for (int k = 0; k <= 200; ++k) c = f.update(k * 0.01, 0, 0, 0, 0.01);  // t = 2 s
  EXPECT_NEAR(c.v_mps, 0.2, 1e-9);
  EXPECT_NEAR(c.omega_radps, 0.4, 1e-9);
}

TEST(RouteFollower, EmptyRouteStandsStill) {
  RouteFollower f(RouteConfig{});
  const BodyCommand c = f.update(0.0, 0, 0, 0, 0.01);
  EXPECT_TRUE(f.finished());
  EXPECT_EQ(c.v_mps, 0.0);
  EXPECT_EQ(c.omega_radps, 0.0);
}

}  // namespace
}  // namespace gf::sim
