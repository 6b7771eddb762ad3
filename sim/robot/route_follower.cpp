#include "sim/robot/route_follower.hpp"

#include <algorithm>
#include <cmath>

namespace gf::sim {
namespace {

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

double clampAbs(double x, double lim) { return std::max(-lim, std::min(lim, x)); }

}  // namespace

RouteFollower::RouteFollower(const RouteConfig& route, const RouteFollowerOptions& opt)
    : route_(route), opt_(opt) {
  finished_ = route_.waypoints.empty();
}

BodyCommand RouteFollower::update(double t_s, double x, double y, double yaw, double dt_s) {
  if (!have_prev_) {  // the first segment starts where the robot stands
    prev_x_ = x;
    prev_y_ = y;
    have_prev_ = true;
  }
  bool overridden = false;
  const BodyCommand cmd = activeCommand(t_s, overridden);
  if (overridden) return ramp(cmd, dt_s);
  if (finished_ || t_s < wait_until_s_) return ramp(BodyCommand{}, dt_s);
  return ramp(pursue(t_s, x, y, yaw), dt_s);
}

BodyCommand RouteFollower::activeCommand(double t_s, bool& found) const {
  found = false;
  BodyCommand c;
  for (const VelocityCommand& vc : route_.commands) {  // the last matching window wins
    if (t_s >= vc.start_s && t_s < vc.end_s) {
      c.v_mps = vc.v_mps;
      c.omega_radps = vc.omega_radps;
      found = true;
    }
  }
  return c;
}

// Pure pursuit along the segment prev -> target; turn on the spot for large heading errors.
BodyCommand RouteFollower::pursue(double t_s, double x, double y, double yaw) {
  const Waypoint& wp = route_.waypoints[target_];
  const double dist = std::hypot(wp.x - x, wp.y - y);
  if (dist < opt_.reach_radius_m) {
    advance(t_s);
    return BodyCommand{};
  }
  // Look-ahead point: project onto the segment, move lookahead_m along it, clamp at target.
  const double sx = wp.x - prev_x_, sy = wp.y - prev_y_;
  const double len = std::max(std::hypot(sx, sy), 1e-9);
  const double along = ((x - prev_x_) * sx + (y - prev_y_) * sy) / len;
  const double s = std::min(len, std::max(0.0, along) + route_.lookahead_m);
  const double lx = prev_x_ + sx * s / len - x, ly = prev_y_ + sy * s / len - y;
  const double ld = std::max(std::hypot(lx, ly), 1e-6);
  const double alpha = wrapAngle(std::atan2(ly, lx) - yaw);

  BodyCommand c;
  if (std::abs(alpha) > opt_.turn_in_place_rad) {
    c.omega_radps = clampAbs(opt_.heading_gain * alpha, opt_.max_omega_radps);
    return c;
  }
  c.v_mps = std::min(wp.speed_mps, approachSpeed(target_, dist));
  c.v_mps *= std::pow(std::cos(alpha), 2);  // slow down while the heading error is large
  c.omega_radps = clampAbs(c.v_mps * 2.0 * std::sin(alpha) / ld, opt_.max_omega_radps);
  return c;
}

void RouteFollower::advance(double t_s) {
  const Waypoint& wp = route_.waypoints[target_];
  if (wp.stop_s > 0) wait_until_s_ = t_s + wp.stop_s;
  prev_x_ = wp.x;
  prev_y_ = wp.y;
  if (target_ + 1 < route_.waypoints.size()) {
    ++target_;
  } else if (route_.loop) {
    target_ = 0;
  } else {
    finished_ = true;  // the last wait (if any) still applies: finished after it via update()
  }
}

// Heading change at waypoint i between its incoming and outgoing segments, rad (pi: stop).
double RouteFollower::turnAngleAt(std::size_t i) const {
  const auto& w = route_.waypoints;
  const bool last = i + 1 >= w.size();
  if ((last && !route_.loop) || w[i].stop_s > 0) return M_PI;
  const Waypoint& next = last ? w[0] : w[i + 1];
  const double in = std::atan2(w[i].y - prev_y_, w[i].x - prev_x_);
  const double out = std::atan2(next.y - w[i].y, next.x - w[i].x);
  return std::abs(wrapAngle(out - in));
}

// Speed from which the robot can still brake at max_accel before a stop or sharp turn.
double RouteFollower::approachSpeed(std::size_t i, double dist) const {
  if (turnAngleAt(i) < opt_.sharp_turn_rad) return 1e9;
  const double a = std::max(route_.max_accel, 1e-3);
  const double to_go = std::max(0.0, dist - opt_.reach_radius_m);
  return std::max(opt_.min_approach_mps, std::sqrt(2.0 * a * 0.8 * to_go));
}

BodyCommand RouteFollower::ramp(const BodyCommand& target, double dt_s) {
  const double dv = route_.max_accel * dt_s;
  const double dw = opt_.max_alpha_radps2 * dt_s;
  last_.v_mps += clampAbs(target.v_mps - last_.v_mps, dv);
  last_.omega_radps += clampAbs(target.omega_radps - last_.omega_radps, dw);
  return last_;
}

}  // namespace gf::sim
