#include "sim/faults/sensor_faults.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/faults/fault_params.hpp"
#include "sim/world/rng_streams.hpp"

namespace gf::sim {
namespace {

bool isSensorFault(const std::string& type) {
  return type == "imu_dropout" || type == "wheel_dropout" || type == "camera_dropout" ||
         type == "wheel_noise_burst";
}

bool inWindow(const FaultSpec& f, double t_s) { return t_s >= f.start_s && t_s < f.end_s; }

}  // namespace

SensorFaults::SensorFaults(const std::vector<FaultSpec>& faults, std::uint64_t seed)
    : rng_(streamSeed(seed, RngStream::kFaults)) {
  for (const FaultSpec& f : faults)
    if (isSensorFault(f.type)) faults_.push_back(f);
}

bool SensorFaults::dropped(const char* type, double t_s) const {
  return std::any_of(faults_.begin(), faults_.end(),
                     [&](const FaultSpec& f) { return f.type == type && inWindow(f, t_s); });
}

void SensorFaults::apply(std::vector<Measurement>& batch) {
  if (faults_.empty()) return;
  batch.erase(std::remove_if(batch.begin(), batch.end(), [&](Measurement& x) { return !keep(x); }),
              batch.end());
}

// False to drop x; adds the burst noise to wheel samples.
bool SensorFaults::keep(Measurement& x) {
  const double t = toSec(timeOf(x));
  if (std::holds_alternative<ImuSample>(x)) return !dropped("imu_dropout", t);
  if (std::holds_alternative<RgbdFrame>(x)) return !cameraDropped(t);
  auto* w = std::get_if<WheelSample>(&x);
  if (!w) return true;
  if (dropped("wheel_dropout", t)) return false;
  double var_v = 0, var_w = 0;
  for (const FaultSpec& f : faults_) {
    if (f.type != "wheel_noise_burst" || !inWindow(f, t)) continue;
    var_v += std::pow(faultParam(f, "v_std", 0.1), 2);
    var_w += std::pow(faultParam(f, "omega_std", 0.2), 2);
  }
  if (var_v > 0 || var_w > 0) {
    w->v_mps += std::sqrt(var_v) * normal_(rng_);
    w->omega_radps += std::sqrt(var_w) * normal_(rng_);
  }
  return true;
}

}  // namespace gf::sim
