#include "sim/faults/fault_params.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace gf::sim {

double faultParam(const FaultSpec& f, const std::string& name, double def) {
  const auto it = f.params.find(name);
  return it == f.params.end() ? def : it->second;
}

const std::vector<std::string>& faultParamNames(const std::string& type) {
  static const std::map<std::string, std::vector<std::string>> names = {
      {"wheel_slip", {"friction"}},
      {"suspension", {"lift_m"}},
      {"carpet_pull", {"speed", "ramp_s", "dir_deg", "x", "y"}},
      {"occlusion", {"fraction"}},
      {"darkness", {"gain"}},
      {"motion_blur", {"exposure_s", "subframes"}},
      {"people", {}},
      {"gnss_blockage", {}},
      {"gnss_few_sats", {"count"}},
      {"gnss_nlos", {"count", "bias_m", "cn0_drop_db"}},
  };
  const auto it = names.find(type);
  if (it == names.end()) {
    std::string known;
    for (const auto& kv : names) known += (known.empty() ? "" : ", ") + kv.first;
    throw std::runtime_error("sim: unknown fault type '" + type + "', expected one of: " + known);
  }
  return it->second;
}

void validateFault(const FaultSpec& f) {
  if (!(f.end_s > f.start_s)) {
    throw std::runtime_error("sim: fault '" + f.type + "' needs end_s > start_s");
  }
  const auto& known = faultParamNames(f.type);
  for (const auto& kv : f.params) {
    if (std::find(known.begin(), known.end(), kv.first) == known.end()) {
      throw std::runtime_error("sim: fault '" + f.type + "' has no parameter '" + kv.first + "'");
    }
  }
  auto positive = [&](const char* n, double def) {
    if (!(faultParam(f, n, def) > 0)) {
      throw std::runtime_error("sim: fault '" + f.type + "': " + n + " must be > 0");
    }
  };
  if (f.type == "wheel_slip") positive("friction", 0.05);
  if (f.type == "suspension") positive("lift_m", 0.03);
  if (f.type == "carpet_pull") positive("ramp_s", 0.5);
  if (f.type == "darkness") positive("gain", 0.03);
  if (f.type == "motion_blur") {
    positive("exposure_s", 0.03);
    if (faultParam(f, "subframes", 8) < 2) {
      throw std::runtime_error("sim: fault 'motion_blur': subframes must be >= 2");
    }
  }
  const double frac = faultParam(f, "fraction", 1.0);
  if (f.type == "occlusion" && !(frac > 0 && frac <= 1)) {
    throw std::runtime_error("sim: fault 'occlusion': fraction must be in (0, 1]");
  }
}

}  // namespace gf::sim
