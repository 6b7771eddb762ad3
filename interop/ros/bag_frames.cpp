#include "interop/ros/bag_frames.hpp"

#include <cmath>

#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>

#include "interop/ros/ros_convert.hpp"

namespace gf::ros_interop::detail {

FrameStream::FrameStream(rosbag::Bag& bag, const std::string& bag_name, const std::string& color_topic,
                         const std::string& depth_topic, const CameraIntrinsics& cam, double pair_tolerance_s)
    : bag_name_(bag_name), color_topic_(color_topic), depth_topic_(depth_topic), cam_(cam),
      tol_ns_(static_cast<TimeNs>(std::llround(pair_tolerance_s * 1e9))),
      color_order_(bag_name, color_topic), depth_order_(bag_name, depth_topic) {
  const std::string ct = requireTopic(bag, bag_name, color_topic, {"sensor_msgs/Image", "sensor_msgs/CompressedImage"});
  compressed_ = ct == "sensor_msgs/CompressedImage";
  requireTopic(bag, bag_name, depth_topic, {"sensor_msgs/Image"});
  color_view_ = std::make_unique<rosbag::View>(bag, rosbag::TopicQuery(color_topic));
  depth_view_ = std::make_unique<rosbag::View>(bag, rosbag::TopicQuery(depth_topic));
  color_count_ = color_view_->size();
  color_it_ = color_view_->begin();
  depth_it_ = depth_view_->begin();
}

void FrameStream::checkSize(const cv::Mat& img, const std::string& topic, const ros::Time& t) const {
  if (img.cols != cam_.width || img.rows != cam_.height)
    throw topicError(bag_name_, topic, t, "image is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                                              ", the calibration says " + std::to_string(cam_.width) + "x" +
                                              std::to_string(cam_.height));
}

// Decodes the next colour message into f (t_ns and rgb); false at the end of the topic.
bool FrameStream::readColor(RgbdFrame& f) {
  if (color_it_ == color_view_->end()) return false;
  const ros::Time bag_t = color_it_->getTime();
  ros::Time stamp;
  try {
    if (compressed_) {
      const auto m = color_it_->instantiate<sensor_msgs::CompressedImage>();
      stamp = m->header.stamp;
      color_order_.check(stamp);
      f.rgb = colorFromCompressed(*m);
    } else {
      const auto m = color_it_->instantiate<sensor_msgs::Image>();
      stamp = m->header.stamp;
      color_order_.check(stamp);
      f.rgb = colorFromMsg(*m);
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw topicError(bag_name_, color_topic_, stamp.isZero() ? bag_t : stamp, e.what());
  }
  checkSize(f.rgb, color_topic_, stamp);
  f.t_ns = fromRosTime(stamp);
  ++color_it_;
  return true;
}

// The oldest not yet used depth image (decoded once), or nullopt at the end of the topic.
std::optional<FrameStream::Depth> FrameStream::peekDepth() {
  if (pending_depth_ || depth_it_ == depth_view_->end()) return pending_depth_;
  const ros::Time bag_t = depth_it_->getTime();
  Depth d;
  try {
    const auto m = depth_it_->instantiate<sensor_msgs::Image>();
    d.stamp = m->header.stamp;
    depth_order_.check(d.stamp);
    d.mm = depthFromMsg(*m);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw topicError(bag_name_, depth_topic_, d.stamp.isZero() ? bag_t : d.stamp, e.what());
  }
  checkSize(d.mm, depth_topic_, d.stamp);
  ++depth_it_;
  pending_depth_ = std::move(d);
  return pending_depth_;
}

std::optional<RgbdFrame> FrameStream::next() {
  RgbdFrame f;
  while (readColor(f)) {
    // Drop depth images older than this colour frame's window; pair the first one inside it.
    for (auto d = peekDepth(); d; d = peekDepth()) {
      const TimeNs dt = fromRosTime(d->stamp) - f.t_ns;
      if (dt < -tol_ns_) {
        pending_depth_.reset();
        continue;
      }
      if (dt > tol_ns_) break;
      f.depth = d->mm;
      pending_depth_.reset();
      return f;
    }
    ++unpaired_;
  }
  return std::nullopt;
}

}  // namespace gf::ros_interop::detail
