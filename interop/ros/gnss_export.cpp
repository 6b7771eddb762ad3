#include "interop/ros/gnss_export.hpp"

#include <filesystem>

#include "estimator/gnss/rinex_nav.hpp"
#include "interop/ros/gnss_convert.hpp"
#include "interop/ros/ros_convert.hpp"

namespace gf::ros_interop {

void writeGnssNav(const gnss::NavData& nav, rosbag::Bag& bag, const BagTopics& topics, GnssExportInfo& info) {
  const ros::Time t0 = ros::TIME_MIN;  // before every epoch
  for (const gnss::KeplerEphemeris& e : nav.kepler) {
    if (satNumber(e.sys, e.prn) == 0) {
      ++info.skipped_sats;
      continue;
    }
    bag.write(topics.gnss_ephem, t0, toEphemMsg(e));
    ++info.ephem;
  }
  for (const gnss::GlonassEphemeris& g : nav.glonass) {
    if (satNumber(GnssSystem::GLONASS, g.prn) == 0) {
      ++info.skipped_sats;
      continue;
    }
    bag.write(topics.gnss_glo_ephem, t0, toGloEphemMsg(g));
    ++info.glo_ephem;
  }
  if (nav.iono_gps.valid) {
    const auto m = toIonoMsg(nav.iono_gps, t0);
    info.iono = m.data;
    bag.write(topics.gnss_iono, t0, m);
    ++info.iono_msgs;
  }
  info.present = info.present || info.ephem + info.glo_ephem > 0;
}

void writeDatasetGnssNav(const std::string& dataset_dir, const std::string& nav_path, rosbag::Bag& bag,
                         const BagTopics& topics, GnssExportInfo& info) {
  if (!nav_path.empty()) return writeGnssNav(gnss::readRinexNav(nav_path), bag, topics, info);
  const std::filesystem::path nav = std::filesystem::path(dataset_dir) / "gnss" / "nav.rnx";
  if (std::filesystem::exists(nav)) writeGnssNav(gnss::readRinexNav(nav.string()), bag, topics, info);
}

void writeGnssEpoch(const GnssEpoch& e, rosbag::Bag& bag, const BagTopics& topics, GnssExportInfo& info) {
  const ros::Time t = toRosTime(e.t_ns);
  bag.write(topics.gnss_meas, t < ros::TIME_MIN ? ros::TIME_MIN : t, toGnssMeasMsg(e));
  if (info.meas == 0) info.gnss_local_time_diff_s = kGpsEpochUnixS + e.gps_time_s - toSec(e.t_ns);
  ++info.meas;
  info.present = true;
}

}  // namespace gf::ros_interop
