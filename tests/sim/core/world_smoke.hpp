// Shared world smoke run of the world tests (tests/sim/faults, tests/sim/render): load a world
// with the robot, drive a fixed 10 s route at 160x120 / 15 Hz, report what happened. The
// simulator throws on any MuJoCo warning; the caller asserts on the result.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>
#include <variant>
#include <vector>

#include "sim/simulator.hpp"
#include "sim/world/scene_loader.hpp"
#include "tests/sim/core/sim_test_util.hpp"

namespace gf::sim::test {

struct WorldSmoke {
  double load_s = 0;       ///< wall time of loading the scene [s]
  int frames = 0;          ///< camera frames produced in the 10 s
  double final_x_m = 0;    ///< true body x at the end [m] (the route drives ~3 m along +x)
  std::string error;       ///< what the simulator threw, empty when it ran through
};

inline WorldSmoke runWorldSmoke(const std::string& world) {
  using Clock = std::chrono::steady_clock;
  SimConfig c;
  c.world_path = assetPath("worlds/" + world);
  c.robot_path = assetPath("robot/robot.xml");
  c.duration_s = 10;
  c.camera.width = 160;
  c.camera.height = 120;
  c.route.commands = {{0.5, 6.0, 0.6, 0.0}, {6.0, 8.0, 0.0, 1.0}, {8.0, 10.0, 0.5, 0.0}};
  WorldSmoke r;
  const auto t0 = Clock::now();
  try {
    ModelPtr m = loadScene(c.world_path, c.robot_path);
    r.load_s = std::chrono::duration<double>(Clock::now() - t0).count();
    Simulator sim(c);
    std::vector<Measurement> out;
    while (sim.next(out)) {
      for (const Measurement& x : out) r.frames += std::holds_alternative<RgbdFrame>(x);
      out.clear();
    }
    r.final_x_m = sim.truth().back().T_w_b.p.x();
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  std::printf("%s: load %.2f s, %d frames, final x %.2f m%s%s\n", world.c_str(), r.load_s,
              r.frames, r.final_x_m, r.error.empty() ? "" : ", error: ", r.error.c_str());
  return r;
}

}  // namespace gf::sim::test
