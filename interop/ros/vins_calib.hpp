// Our Calibration from a Ground-Fusion / VINS-Fusion node configuration (OpenCV "%YAML:1.0"):
// the inverse of writeGroundFusionConfig, for running our estimator on bags recorded for those
// nodes (e.g. Ground-Challenge, M2DGR-plus) with their published configs.
//
// Read: image_width/height, cam0_calib (camodocal file relative to the config: PINHOLE ->
// radtan k1 k2 p1 p2, KANNALA_BRANDT -> equidistant k2..k5, mu mv u0 v0), body_T_cam0 (body =
// IMU frame), body_T_wheel (identity when absent), acc_n gyr_n acc_w gyr_w g_norm,
// wheel_velocity_noise_sigma, wheel_gyro_noise_sigma, depth_threshold (-> depth_max_m).
#pragma once

#include <string>

#include "estimator/types/calibration.hpp"

namespace gf::ros_interop {

/// Throws gf::InputError naming the file and the key that is missing or malformed.
Calibration calibrationFromVinsConfig(const std::string& config_path);

}  // namespace gf::ros_interop
