// Internal helpers of the bag reader: topic lookup with type checks, strict per-topic reading
// and error messages that name the bag, the topic and the time. Not part of the public API.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include "estimator/io/strict_yaml.hpp"

namespace gf::ros_interop::detail {

/// "bag.bag: topic '/x' at 12.000000000 s: what".
InputError topicError(const std::string& bag, const std::string& topic, const ros::Time& t,
                      const std::string& what);

/// Datatype of `topic` ("" when the bag has no such topic). Throws when its connections disagree.
std::string topicType(rosbag::Bag& bag, const std::string& bag_name, const std::string& topic);

/// Throws InputError when `topic` is absent ("not found; the bag has: ...") or its type is not
/// one of `types`. Returns the type found.
std::string requireTopic(rosbag::Bag& bag, const std::string& bag_name, const std::string& topic,
                         const std::vector<std::string>& types);

/// Checks that stamps on one topic strictly increase; remembers the previous stamp.
class StampOrder {
 public:
  StampOrder(std::string bag, std::string topic) : bag_(std::move(bag)), topic_(std::move(topic)) {}
  void check(const ros::Time& stamp);
 private:
  std::string bag_, topic_;
  ros::Time prev_;
  bool first_ = true;
};

/// Calls `f(message)` for every message of `topic` (type M) in bag order, checking stamp order.
/// Deserialisation failures (a truncated bag) become InputError naming topic and time.
template <class M>
void forEachMessage(rosbag::Bag& bag, const std::string& bag_name, const std::string& topic,
                    const std::function<void(const M&)>& f) {
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  StampOrder order(bag_name, topic);
  ros::Time last;  // bag time of the last good message
  try {
    for (const rosbag::MessageInstance& mi : view) {
      last = mi.getTime();
      const auto msg = mi.instantiate<M>();
      if (!msg) throw topicError(bag_name, topic, last, "message is not a " + std::string(ros::message_traits::datatype<M>()));
      if constexpr (ros::message_traits::HasHeader<M>::value) order.check(msg->header.stamp);  // String: no stamp
      f(*msg);
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw topicError(bag_name, topic, last, std::string("cannot read the message (truncated or corrupt bag?): ") + e.what());
  }
}

}  // namespace gf::ros_interop::detail
