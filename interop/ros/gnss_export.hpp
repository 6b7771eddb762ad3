// GNSS part of the bag export, in GVINS' gnss_comm messages: each GnssEpoch of the dataset
// stream as a GnssMeasMsg (bag time = the epoch's t_ns), and the dataset's gnss/nav.rnx as
// GnssEphemMsg / GnssGloEphemMsg records plus one StampedFloat64Array with the 8 Klobuchar
// numbers, all at the bag's first time so a node has them before the first epoch.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <rosbag/bag.h>

#include "estimator/gnss/ephemeris.hpp"
#include "interop/ros/topics.hpp"

namespace gf::ros_interop {

struct GnssExportInfo {
  bool present = false;                  // GNSS epochs or a navigation file were exported
  std::size_t meas = 0, ephem = 0, glo_ephem = 0, iono_msgs = 0, skipped_sats = 0;
  double gnss_local_time_diff_s = 18.0;  // GPST (s since 1970, gnss_comm's time2sec) - ROS stamp
  std::vector<double> iono = std::vector<double>(8, 0.0);  // Klobuchar alpha0..3, beta0..3
};

/// GPS epoch (1980-01-06) as seconds since 1970: gnss_comm's gtime_t origin.
constexpr double kGpsEpochUnixS = 315964800.0;

/// Writes navigation data (ephemerides of systems gnss_comm numbers, iono) to the GNSS topics.
void writeGnssNav(const gnss::NavData& nav, rosbag::Bag& bag, const BagTopics& topics, GnssExportInfo& info);
/// Reads `nav_path` (or, when empty, `dataset_dir`/gnss/nav.rnx if present) and writes it.
void writeDatasetGnssNav(const std::string& dataset_dir, const std::string& nav_path, rosbag::Bag& bag,
                         const BagTopics& topics, GnssExportInfo& info);
/// Writes one epoch; the first one fixes gnss_local_time_diff_s.
void writeGnssEpoch(const GnssEpoch& e, rosbag::Bag& bag, const BagTopics& topics, GnssExportInfo& info);

}  // namespace gf::ros_interop
