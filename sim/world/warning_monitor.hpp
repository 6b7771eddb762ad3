// Turns MuJoCo's silent warnings (NaN resets, full contact buffers, ...) into exceptions.
#pragma once

#include <array>

#include <mujoco/mujoco.h>

namespace gf::sim {

class WarningMonitor {
 public:
  /// Remembers the current counters (call after setup, before the first checked step).
  void reset(const mjData* d);
  /// Throws std::runtime_error naming any warning raised since the last call.
  void check(const mjData* d, double t_s);

  static const char* name(int warning);

 private:
  std::array<int, mjNWARNING> seen_{};
};

}  // namespace gf::sim
