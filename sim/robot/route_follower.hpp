// Route follower: pure pursuit through waypoints with target speeds, waits and an optional
// loop; timed velocity commands override it. Output is a body velocity (v, omega), ramped.
#pragma once

#include <cstddef>

#include "sim/sim_config.hpp"

namespace gf::sim {

struct BodyCommand {
  double v_mps = 0;        // forward speed, m/s
  double omega_radps = 0;  // yaw rate, rad/s
};

struct RouteFollowerOptions {
  double reach_radius_m = 0.08;   // a waypoint counts as reached inside this distance, m
  double max_omega_radps = 1.2;   // yaw-rate limit, rad/s
  double max_alpha_radps2 = 3.0;  // yaw-acceleration limit, rad/s^2
  double turn_in_place_rad = 0.4; // heading error above which the robot turns on the spot, rad
  double heading_gain = 2.5;      // yaw rate per rad of heading error when turning on the spot
  double sharp_turn_rad = 0.5;    // slow down before waypoints whose turn exceeds this, rad
  double min_approach_mps = 0.05; // floor of the approach speed near a stop / sharp turn, m/s
};

class RouteFollower {
 public:
  explicit RouteFollower(const RouteConfig& route, const RouteFollowerOptions& opt = {});

  /// One control update at scenario time t_s from the true planar pose (x, y, yaw) of the
  /// body; dt_s is the control period (for the ramps).
  BodyCommand update(double t_s, double x, double y, double yaw, double dt_s);
  /// True once the last waypoint of a non-loop route has been reached.
  bool finished() const { return finished_; }
  std::size_t targetIndex() const { return target_; }

 private:
  BodyCommand activeCommand(double t_s, bool& found) const;
  BodyCommand pursue(double t_s, double x, double y, double yaw);
  void advance(double t_s);
  double turnAngleAt(std::size_t i) const;
  double approachSpeed(std::size_t i, double dist) const;
  BodyCommand ramp(const BodyCommand& target, double dt_s);

  RouteConfig route_;
  RouteFollowerOptions opt_;
  std::size_t target_ = 0;      // index of the waypoint being approached
  bool have_prev_ = false;      // segment start known (false: first segment starts at robot)
  double prev_x_ = 0, prev_y_ = 0;
  double wait_until_s_ = -1;    // waiting at a reached waypoint until this time
  bool finished_ = false;
  BodyCommand last_;            // last (ramped) output
};

}  // namespace gf::sim
