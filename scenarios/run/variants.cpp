#include "scenarios/run/variants.hpp"

#include <map>

#include "estimator/io/strict_yaml.hpp"

namespace gf {
namespace {

const std::map<std::string, std::vector<std::string>>& table() {
  static const std::map<std::string, std::vector<std::string>> t = {
      {"vio_no_wheel", {"use_wheel=false"}},              // VINS-RGBD-like: no wheel factors
      {"imu_gyro_wheel", {"imu_gyro_for_wheel=true"}},    // wheel yaw rate replaced by the IMU gyro z
      {"no_depth", {"use_depth=false"}},                  // monocular-style landmarks
      {"no_planar", {"use_planar=false"}},                // without the ground-robot constraint
      // wheel factors never dropped: neither the anomaly check nor the ZUPT's turning-wheel rule
      {"no_anomaly_detection", {"use_wheel_anomaly=false", "zupt_drop_wheel=false"}},
      {"no_consistency_check", {"use_consistency_check=false"}},  // dynamic features kept
      {"no_zupt", {"use_zupt=false"}},                    // no zero-velocity update
      {"no_gnss", {"gnss.enable=false"}},                 // GNSS scenarios: the local estimate only
      {"no_lowspeed_gating", {"gnss.use_lowspeed_gate=false"}},  // GNSS used at any speed
      // GVINS-style pseudorange/Doppler factors on the window poses instead of the anchor filter
      {"window_coupling", {"gnss.pose_coupling=true"}},
  };
  return t;
}

}  // namespace

bool isEstimatorVariant(const std::string& name) { return table().count(name) > 0; }

std::vector<std::string> variantOverrides(const std::string& name) {
  const auto it = table().find(name);
  if (it == table().end()) throw InputError("unknown estimator variant '" + name + "'");
  return it->second;
}

std::vector<std::string> variantNames() {
  std::vector<std::string> out;
  for (const auto& [k, v] : table()) out.push_back(k);
  return out;
}

}  // namespace gf
