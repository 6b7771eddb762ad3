// Shared helpers of the sim-core tests: configs on the flat test world, stream runners.
#pragma once

#include <string>
#include <vector>

#include "sim/simulator.hpp"

namespace gf::sim::test {

inline std::string assetPath(const std::string& rel) {
  return std::string(GF_TEST_DATA_DIR) + "/assets/" + rel;
}

/// Flat world, camera off, default sensors, standing still.
inline SimConfig flatConfig(double duration_s, std::uint64_t seed = 7) {
  SimConfig c;
  c.world_path = assetPath("worlds/flat.xml");
  c.robot_path = assetPath("robot/robot.xml");
  c.duration_s = duration_s;
  c.seed = seed;
  c.camera.enabled = false;
  return c;
}

/// No IMU / wheel noise or bias at all: the true signals.
inline void noiseFree(SimConfig& c) {
  c.imu.acc_n = c.imu.gyr_n = c.imu.acc_w = c.imu.gyr_w = 0;
  c.imu.acc_bias_init = c.imu.gyr_bias_init = 0;
  c.wheel.v_noise_std = c.wheel.omega_noise_std = 0;
}

struct Streams {
  std::vector<ImuSample> imu;
  std::vector<WheelSample> wheel;
  std::vector<Measurement> all;
};

/// Runs the whole scenario.
inline Streams runAll(Simulator& sim) {
  Streams s;
  std::vector<Measurement> out;
  while (sim.next(out)) {
  }
  for (const Measurement& m : out) {
    if (auto* i = std::get_if<ImuSample>(&m)) s.imu.push_back(*i);
    if (auto* w = std::get_if<WheelSample>(&m)) s.wheel.push_back(*w);
  }
  s.all = std::move(out);
  return s;
}

}  // namespace gf::sim::test
