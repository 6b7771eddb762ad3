// GNSS part of the bag export: a dataset's gnss/obs.rnx and gnss/nav.rnx as GVINS' gnss_comm
// messages (GnssMeasMsg per epoch, GnssEphemMsg / GnssGloEphemMsg per broadcast record,
// StampedFloat64Array with the 8 Klobuchar numbers).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <rosbag/bag.h>

#include "interop/ros/topics.hpp"

namespace gf::ros_interop {

struct GnssExportInfo {
  bool present = false;                  // the dataset has gnss/obs.rnx and gnss/nav.rnx
  std::size_t meas = 0, ephem = 0, glo_ephem = 0, iono_msgs = 0;
  double gnss_local_time_diff_s = 18.0;  // GPST (s since 1970) - ROS stamp, for the node config
  std::vector<double> iono = std::vector<double>(8, 0.0);  // Klobuchar alpha0..3, beta0..3
};

/// Writes the GNSS topics when the dataset has gnss/; otherwise returns {present = false}.
GnssExportInfo writeGnssTopics(const std::string& dataset_dir, const nlohmann::json& manifest,
                               rosbag::Bag& bag, const BagTopics& topics);

}  // namespace gf::ros_interop
