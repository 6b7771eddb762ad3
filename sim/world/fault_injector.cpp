#include "sim/world/fault_injector.hpp"

#include <stdexcept>

namespace gf::sim {

FaultInjector::FaultInjector(const std::vector<FaultSpec>& faults) : faults_(faults) {
  for (const FaultSpec& f : faults_) {
    if (!(f.end_s > f.start_s)) {
      throw std::runtime_error("sim: fault '" + f.type + "' needs end_s > start_s");
    }
    throw std::runtime_error("sim: fault type " + f.type + " not implemented yet");
  }
}

void FaultInjector::applyPhysics(mjModel* /*m*/, mjData* /*d*/, double /*t_s*/) {}

void FaultInjector::applySensors(std::vector<Measurement>& /*batch*/) {}

}  // namespace gf::sim
