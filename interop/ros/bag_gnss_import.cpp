#include "interop/ros/bag_gnss_import.hpp"

#include <functional>

#include <rosbag/view.h>

#include "interop/ros/bag_detail.hpp"
#include "interop/ros/gnss_convert.hpp"
#include "interop/ros/ros_convert.hpp"

namespace gf::ros_interop::detail {
namespace {

// Calls f(message, bag time) for each message of an optional header-less topic of type M.
template <class M>
void forEachRaw(rosbag::Bag& bag, const std::string& bag_name, const std::string& topic,
                const std::function<void(const M&, const ros::Time&)>& f) {
  if (topicType(bag, bag_name, topic).empty()) return;
  requireTopic(bag, bag_name, topic, {ros::message_traits::datatype<M>()});
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  ros::Time last;
  try {
    for (const rosbag::MessageInstance& mi : view) {
      last = mi.getTime();
      const auto msg = mi.instantiate<M>();
      if (!msg) throw topicError(bag_name, topic, last, "message is not a " + std::string(ros::message_traits::datatype<M>()));
      f(*msg, last);
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw topicError(bag_name, topic, last, std::string("cannot read the message: ") + e.what());
  }
}

}  // namespace

std::vector<GnssEpoch> readGnssEpochs(rosbag::Bag& bag, const std::string& bag_name, const BagTopics& topics) {
  std::vector<GnssEpoch> out;
  forEachRaw<gnss_comm::GnssMeasMsg>(bag, bag_name, topics.gnss_meas,
                                     [&](const gnss_comm::GnssMeasMsg& m, const ros::Time& t) {
                                       // The export clamps t = 0 to rosbag's minimum (1 ns): undo that.
                                       const TimeNs t_ns = t == ros::TIME_MIN ? 0 : fromRosTime(t);
                                       if (!out.empty() && t_ns <= out.back().t_ns)
                                         throw topicError(bag_name, topics.gnss_meas, t, "two GNSS epochs at one bag time");
                                       try {
                                         out.push_back(fromGnssMeasMsg(m, t_ns));
                                       } catch (const std::invalid_argument& e) {
                                         throw topicError(bag_name, topics.gnss_meas, t, e.what());
                                       }
                                     });
  recomputeLockCounts(out);
  return out;
}

gnss::NavData readGnssNav(rosbag::Bag& bag, const std::string& bag_name, const BagTopics& topics) {
  gnss::NavData nav;
  const auto wrap = [&](const std::string& topic, const ros::Time& t, const std::function<void()>& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      throw topicError(bag_name, topic, t, e.what());
    }
  };
  forEachRaw<gnss_comm::GnssEphemMsg>(bag, bag_name, topics.gnss_ephem, [&](const auto& m, const ros::Time& t) {
    wrap(topics.gnss_ephem, t, [&] { nav.kepler.push_back(fromEphemMsg(m)); });
  });
  forEachRaw<gnss_comm::GnssGloEphemMsg>(bag, bag_name, topics.gnss_glo_ephem, [&](const auto& m, const ros::Time& t) {
    wrap(topics.gnss_glo_ephem, t, [&] { nav.glonass.push_back(fromGloEphemMsg(m)); });
  });
  forEachRaw<gnss_comm::StampedFloat64Array>(bag, bag_name, topics.gnss_iono, [&](const auto& m, const ros::Time& t) {
    wrap(topics.gnss_iono, t, [&] { nav.iono_gps = fromIonoMsg(m); });
  });
  return nav;
}

}  // namespace gf::ros_interop::detail
