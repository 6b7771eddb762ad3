// Internal: the RGB-D frames of a bag, decoded one at a time. Colour (Image or CompressedImage)
// and depth (Image) topics are walked in bag order and paired by header stamp.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include "estimator/types/calibration.hpp"
#include "estimator/types/measurements.hpp"
#include "interop/ros/bag_detail.hpp"

namespace gf::ros_interop::detail {

class FrameStream {
 public:
  FrameStream(rosbag::Bag& bag, const std::string& bag_name, const std::string& color_topic,
              const std::string& depth_topic, const CameraIntrinsics& cam, double pair_tolerance_s);
  /// The next paired frame (stamps in ns, not rebased), or nullopt at the end.
  std::optional<RgbdFrame> next();
  std::size_t colorCount() const { return color_count_; }
  std::size_t unpaired() const { return unpaired_; }

 private:
  struct Depth {
    ros::Time stamp;
    cv::Mat mm;
  };
  bool readColor(RgbdFrame& f);
  std::optional<Depth> peekDepth();
  void checkSize(const cv::Mat& img, const std::string& topic, const ros::Time& t) const;

  std::string bag_name_, color_topic_, depth_topic_;
  CameraIntrinsics cam_;
  TimeNs tol_ns_ = 0;
  bool compressed_ = false;
  std::unique_ptr<rosbag::View> color_view_, depth_view_;
  rosbag::View::iterator color_it_, depth_it_;
  StampOrder color_order_, depth_order_;
  std::optional<Depth> pending_depth_;
  std::size_t color_count_ = 0, unpaired_ = 0;
};

}  // namespace gf::ros_interop::detail
