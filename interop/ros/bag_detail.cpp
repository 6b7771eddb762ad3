#include "interop/ros/bag_detail.hpp"

#include <algorithm>
#include <set>

#include "interop/ros/ros_convert.hpp"

namespace gf::ros_interop::detail {

InputError topicError(const std::string& bag, const std::string& topic, const ros::Time& t,
                      const std::string& what) {
  return InputError(bag + ": topic '" + topic + "' at " + formatStamp(t) + ": " + what);
}

std::string topicType(rosbag::Bag& bag, const std::string& bag_name, const std::string& topic) {
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  std::set<std::string> types;
  for (const rosbag::ConnectionInfo* c : view.getConnections()) types.insert(c->datatype);
  if (types.size() > 1)
    throw InputError(bag_name + ": topic '" + topic + "' has messages of several types (" + *types.begin() +
                     ", " + *types.rbegin() + ")");
  return types.empty() ? "" : *types.begin();
}

std::string requireTopic(rosbag::Bag& bag, const std::string& bag_name, const std::string& topic,
                         const std::vector<std::string>& types) {
  std::string type = topicType(bag, bag_name, topic);
  std::string expected;
  for (const auto& t : types) expected += (expected.empty() ? "" : " or ") + t;
  if (type.empty()) {
    rosbag::View all(bag);
    std::set<std::string> have;
    for (const rosbag::ConnectionInfo* c : all.getConnections()) have.insert(c->topic + " (" + c->datatype + ")");
    std::string list;
    for (const auto& h : have) list += (list.empty() ? "" : ", ") + h;
    throw InputError(bag_name + ": topic '" + topic + "' (" + expected + ") not found; the bag has: " +
                     (list.empty() ? "no topics" : list));
  }
  if (std::find(types.begin(), types.end(), type) == types.end())
    throw InputError(bag_name + ": topic '" + topic + "' has type " + type + ", expected " + expected);
  return type;
}

void StampOrder::check(const ros::Time& stamp) {
  if (!first_ && !(stamp > prev_))
    throw topicError(bag_, topic_, stamp, "stamp is not after the previous message's stamp " + formatStamp(prev_) +
                                              " (out-of-order or duplicate stamps)");
  prev_ = stamp;
  first_ = false;
}

}  // namespace gf::ros_interop::detail
