// Internal: the gnss_comm topics of a bag (all optional) as GnssEpochs and NavData.
#pragma once

#include <string>
#include <vector>

#include <rosbag/bag.h>

#include "estimator/gnss/ephemeris.hpp"
#include "estimator/types/measurements.hpp"
#include "interop/ros/topics.hpp"

namespace gf::ros_interop::detail {

/// GnssMeasMsg epochs (t_ns = bag time; lock counts recomputed). Throws InputError naming the
/// topic and time for a wrong type, a repeated bag time or an unreadable message.
std::vector<GnssEpoch> readGnssEpochs(rosbag::Bag& bag, const std::string& bag_name, const BagTopics& topics);
/// Ephemerides (GPS/Galileo/BeiDou and GLONASS) and the last iono message.
gnss::NavData readGnssNav(rosbag::Bag& bag, const std::string& bag_name, const BagTopics& topics);

}  // namespace gf::ros_interop::detail
