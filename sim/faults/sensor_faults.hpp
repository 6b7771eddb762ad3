// Stream-level sensor faults on the released measurements (types and parameters:
// sim/faults/fault_params.hpp):
//   imu_dropout, wheel_dropout, camera_dropout   drop every sample of that stream whose time
//                                                lies in [start_s, end_s)
//   wheel_noise_burst                            extra white Gaussian noise on v_mps and
//                                                omega_radps (std v_std, omega_std; summed in
//                                                variance when windows overlap)
// Deterministic: the burst noise comes from one std::mt19937_64 seeded from the scenario seed,
// drawn once per wheel sample inside a burst window (in stream order).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "estimator/types/measurements.hpp"
#include "sim/sim_config.hpp"

namespace gf::sim {

class SensorFaults {
 public:
  /// Keeps only the faults of the types above (others are ignored here).
  SensorFaults(const std::vector<FaultSpec>& faults, std::uint64_t seed);

  bool empty() const { return faults_.empty(); }
  /// Drops or alters measurements in place, keeping the order of the rest.
  void apply(std::vector<Measurement>& batch);
  /// Whether a camera frame at t_s is dropped (the simulator may skip rendering it).
  bool cameraDropped(double t_s) const { return dropped("camera_dropout", t_s); }

 private:
  bool dropped(const char* type, double t_s) const;
  bool keep(Measurement& x);

  std::vector<FaultSpec> faults_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace gf::sim
