#include "estimator/baselines/baseline.hpp"
#include "estimator/baselines/gnss_baselines.hpp"
#include "estimator/baselines/gyro_wheel_odometry.hpp"
#include "estimator/baselines/imu_wheel_eskf.hpp"
#include "estimator/baselines/wheel_odometry.hpp"
#include "estimator/io/strict_yaml.hpp"

namespace gf {

std::vector<std::string> baselineNames() {
  return {"wheel_odometry", "gyro_wheel", "eskf", "spp", "spp_loose"};
}

std::unique_ptr<Baseline> makeBaseline(const std::string& name, const Calibration& calib) {
  if (name == "wheel_odometry") return std::make_unique<WheelOdometry>(calib);
  if (name == "gyro_wheel") return std::make_unique<GyroWheelOdometry>(calib);
  if (name == "eskf") return std::make_unique<ImuWheelEskf>(calib);
  if (name == "spp") return std::make_unique<SppBaseline>(calib);  // needs setNavigation()
  if (name == "spp_loose") return std::make_unique<LooseSppFusion>(calib);
  std::string valid;
  for (const auto& n : baselineNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw InputError("unknown baseline '" + name + "': expected one of " + valid);
}

}  // namespace gf
