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
      {"dynamic_objects", {}},
      {"push", {"force_n", "dir_deg"}},
      {"collision", {"force_n", "dir_deg"}},
      {"light_change", {"scale", "period_s"}},
      {"imu_dropout", {}},
      {"wheel_dropout", {}},
      {"camera_dropout", {}},
      {"wheel_noise_burst", {"v_std", "omega_std"}},
      {"gnss_blockage", {}},
      {"gnss_few_sats", {"count"}},
      {"gnss_nlos", {"count", "bias_m", "cn0_drop_db"}},
      {"gnss_outage", {}},
      {"gnss_few_satellites", {"count"}},
      {"gnss_multipath", {"prn", "sys", "count", "delay_m", "cn0_drop_db"}},
      {"gnss_noise", {"sigma_m", "dopp_sigma_hz"}},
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
  if (f.type == "push" || f.type == "collision") positive("force_n", 200);
  if (f.type == "light_change") {
    positive("scale", 0.05);
    if (faultParam(f, "period_s", 0) < 0) {
      throw std::runtime_error("sim: fault 'light_change': period_s must be >= 0");
    }
  }
  if (f.type == "wheel_noise_burst" &&
      (faultParam(f, "v_std", 0.1) < 0 || faultParam(f, "omega_std", 0.2) < 0)) {
    throw std::runtime_error("sim: fault 'wheel_noise_burst': v_std, omega_std must be >= 0");
  }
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

const std::string& faultTruth(const std::string& type) {
  static const std::map<std::string, std::string> truth = {
      {"wheel_slip", "wheel rim speed > ground speed under the wheels; wheel odometry invalid"},
      {"suspension", "body speed ~ 0 while the wheels turn; wheel odometry invalid; stationary"},
      {"carpet_pull", "body moves while the wheels stand still; wheel odometry invalid"},
      {"occlusion", "image (fraction of columns) covered, no depth there; camera degraded"},
      {"darkness", "dark, noisy images; few corners; camera degraded"},
      {"motion_blur", "blurred images; camera degraded"},
      {"people", "walkers in view; their pixels belong to moving objects"},
      {"dynamic_objects", "walkers walk (move) only inside the window, stand still outside"},
      {"push", "external force on the chassis: body pushed, wheels skid; wheel odometry invalid"},
      {"collision", "external force on the chassis: body pushed, wheels skid; wheel odometry invalid"},
      {"light_change", "scene lights scaled (or flickering); image brightness changes"},
      {"imu_dropout", "no IMU samples inside the window"},
      {"wheel_dropout", "no wheel samples inside the window; wheel odometry unavailable"},
      {"camera_dropout", "no camera frames inside the window"},
      {"wheel_noise_burst", "extra white noise on wheel speed and yaw rate; wheel odometry invalid"},
      {"gnss_blockage", "no GNSS epochs inside the window"},
      {"gnss_few_sats", "only the strongest satellites tracked"},
      {"gnss_nlos", "weakest satellites reflected: biased pseudoranges"},
  };
  static const std::string none;
  const auto it = truth.find(type);
  return it == truth.end() ? none : it->second;
}

bool invalidatesWheelOdometry(const std::string& type) {
  return type == "wheel_slip" || type == "suspension" || type == "carpet_pull" ||
         type == "push" || type == "collision" || type == "wheel_dropout" ||
         type == "wheel_noise_burst";
}

bool isPhysicalFault(const std::string& type) {
  return type == "wheel_slip" || type == "suspension" || type == "carpet_pull" ||
         type == "push" || type == "collision";
}

}  // namespace gf::sim
