// The office3 loop for the benchmarks (the route of scenarios/office3.yaml, seed 3, the sim's
// default sensors): what the estimator sees in the gating scenario, rendered in-process.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sim/simulator.hpp"

namespace gf::bench {

inline gf::sim::SimConfig office3(double duration_s) {
  gf::sim::SimConfig c;
  c.world_path = std::string(GF_SOURCE_DATA_DIR) + "/assets/worlds/office.xml";
  c.robot_path = std::string(GF_SOURCE_DATA_DIR) + "/assets/robot/robot.xml";
  c.duration_s = duration_s;
  c.seed = 3;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{3, 0}, {3, 2}, {-3, 2}, {-3, -2}, {3, -2}}) {
    gf::sim::Waypoint w;
    w.x = x;
    w.y = y;
    c.route.waypoints.push_back(w);
  }
  return c;
}

}  // namespace gf::bench
