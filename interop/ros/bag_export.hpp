// Dataset folder (docs/dataset-format.md) -> ROS 1 bag that Ground-Fusion / VINS-RGBD / GVINS
// nodes consume as they are, plus the Ground-Fusion node configuration next to it.
//
// Topics (BagTopics defaults): colour sensor_msgs/Image (bgr8 or rgb8), aligned depth
// sensor_msgs/Image 16UC1 mm with the colour frame's stamp, sensor_msgs/Imu, nav_msgs/Odometry
// (twist.linear.x, twist.angular.z), geometry_msgs/PoseStamped ground truth (body frame), and
// when the dataset has gnss/ the gnss_comm GNSS topics. Header stamps are the dataset's t_ns
// exactly; the bag (receive) time equals the stamp (at least 1 ns: rosbag's minimum).
// The bag is written as "<out>.tmp" and renamed when complete.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "interop/ros/topics.hpp"

namespace gf::ros_interop {

struct ExportOptions {
  BagTopics topics;
  std::string color_encoding = "bgr8";  // bgr8 | rgb8
  std::string compression = "none";     // none | lz4 | bz2 (bag chunk compression)
  bool write_config = true;             // write the Ground-Fusion config next to the bag
  std::string nav_path;                 // RINEX nav file for the ephemeris topics ("" = DATASET/gnss/nav.rnx if present)
  bool peer_wdetect = false;            // the peer's wheel-anomaly detection (the CLI: on with wheel faults)
  std::vector<std::string> peer_sets;   // "key=value" overrides of the generated peer config (e.g. wdetect=0)
};

struct ExportStats {
  std::size_t imu = 0, odom = 0, frames = 0, truth = 0;      // messages per stream
  std::size_t faults = 0, labels = 0;                          // fault timeline and label rows
  std::size_t gnss_meas = 0, gnss_ephem = 0, gnss_glo_ephem = 0, gnss_iono = 0;
  std::string config_path;  // the Ground-Fusion config written ("" when not written)
};

/// Converts `dataset_dir` into `bag_path`. Throws gf::InputError for a bad dataset and
/// std::runtime_error for a failed write (no partial bag is left at bag_path).
ExportStats exportDatasetToBag(const std::string& dataset_dir, const std::string& bag_path,
                               const ExportOptions& opts = {});

}  // namespace gf::ros_interop
