// Ground-Fusion (VINS-Fusion family) node configuration generated from our calibration, so
// `rosrun vins vins_node CONFIG.yaml` + `rosbag play FILE.bag` runs Ground-Fusion on an
// exported bag. OpenCV FileStorage YAML ("%YAML:1.0", !!opencv-matrix) as the node reads it.
//
// Choices (respecting the node's known quirks):
// - w_replace: 0. With 1 the node takes the wheel yaw rate from -angular_velocity.y of the IMU
//   message (a D435i mounting, y down); our IMU frame is z up, so 1 would feed it the pitch rate.
// - body = IMU frame: body_T_cam0 = T_imu_cam, body_T_wheel = T_imu_wheel, trusted (estimate 0).
// - show_track: 0 (headless). output_path must exist or the node silently loses vio.txt: the
//   caller creates it (exportDatasetToBag does).
#pragma once

#include <string>
#include <vector>

#include "estimator/types/calibration.hpp"
#include "interop/ros/topics.hpp"

namespace gf::ros_interop {

struct GroundFusionConfigOptions {
  BagTopics topics;
  std::string output_path;            // directory for the node's vio.txt (absolute, ends with '/')
  bool gnss_enable = false;           // bag carries GNSS topics
  double gnss_local_time_diff = 18.0; // s, GNSS time (GPST as seconds since 1970) - ROS stamp
  std::vector<double> iono = std::vector<double>(8, 0.0);  // Klobuchar alpha0..3, beta0..3
  double gnss_elevation_deg = 30.0;   // elevation mask, deg
  double gnss_psr_std = 2.0;          // pseudorange std threshold, m
  double gnss_dopp_std = 2.0;         // Doppler std threshold, Hz
  int gnss_track_num = 5;             // epochs tracked before a satellite is used
  // The peer's wheel-anomaly detection. On where the recording has wheel faults: with it the
  // original flags every frame above ~0.1 m/s as an anomaly on a clean office run (office3), and
  // without it it fails the carpet and suspension cases (anomaly, static).
  bool wdetect = false;
  std::vector<std::string> sets;      // "key=value": replaces the generated line "key: ..."
};

/// Throws std::invalid_argument when a "key=value" of `sets` is malformed or names no key of the
/// generated config (checked before anything is written).
void checkPeerSets(const std::vector<std::string>& sets);

/// Writes CONFIG (the node's YAML) and, next to it, CAM_FILE (camera intrinsics in camodocal
/// format: PINHOLE for none/radtan, KANNALA_BRANDT for equidistant). cam0_calib in CONFIG names
/// CAM_FILE relative to CONFIG's folder. Both written atomically. Throws std::runtime_error.
void writeGroundFusionConfig(const std::string& config_path, const std::string& cam_file_name,
                             const Calibration& c, const GroundFusionConfigOptions& o);

/// The camera intrinsics file alone (camodocal YAML).
std::string cameraCalibYaml(const CameraIntrinsics& cam);

}  // namespace gf::ros_interop
