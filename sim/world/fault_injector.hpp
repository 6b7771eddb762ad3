// Fault-injection hook. Called once per physics step before the step, and once per produced
// measurement batch. No fault type is implemented yet: construction rejects every fault with
// "fault type X not implemented yet". Implementations land here (physics faults: friction,
// suspension, carpet; sensor faults: occlusion, darkness, blur, dropout, GNSS blockage).
#pragma once

#include <vector>

#include <mujoco/mujoco.h>

#include "sim/sim_config.hpp"
#include "sim/simulator.hpp"

namespace gf::sim {

class FaultInjector {
 public:
  /// Validates the fault list; throws std::runtime_error for unknown/unimplemented types or
  /// bad windows.
  explicit FaultInjector(const std::vector<FaultSpec>& faults);

  /// Physics hook at scenario time t_s, before the step from t_s (may edit model parameters
  /// and ctrl of fault bodies).
  void applyPhysics(mjModel* m, mjData* d, double t_s);
  /// Sensor hook: may drop or alter measurements produced in this step (in time order).
  void applySensors(std::vector<Measurement>& batch);

  /// What is injected, and when.
  const std::vector<FaultEvent>& timeline() const { return timeline_; }

 private:
  std::vector<FaultSpec> faults_;
  std::vector<FaultEvent> timeline_;
};

}  // namespace gf::sim
