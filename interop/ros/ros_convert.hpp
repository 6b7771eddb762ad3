// Conversions between the estimator's measurement structs and ROS 1 messages. Pure functions,
// no bag I/O. Time: header stamps carry the measurement's t_ns exactly (sec + nsec); a negative
// t_ns cannot be a ros::Time and is rejected.
#pragma once

#include <string>

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>

#include "estimator/io/tum.hpp"
#include "estimator/types/calibration.hpp"
#include "estimator/types/measurements.hpp"

namespace gf::ros_interop {

/// t_ns -> ros::Time (exact). Throws std::invalid_argument for t_ns < 0.
ros::Time toRosTime(TimeNs t_ns);
TimeNs fromRosTime(const ros::Time& t);
/// "12.345678901 s" for error messages.
std::string formatStamp(const ros::Time& t);

/// IMU sample -> sensor_msgs/Imu (no orientation: orientation_covariance[0] = -1; diagonal
/// rate covariances from the calibration's noise densities at its rate).
sensor_msgs::Imu toImuMsg(const ImuSample& s, const Calibration& c, const std::string& frame_id);
ImuSample fromImuMsg(const sensor_msgs::Imu& m);

/// Wheel sample -> nav_msgs/Odometry with v in twist.twist.linear.x and the yaw rate in
/// twist.twist.angular.z (AgileX/Scout driver layout). The pose is left at identity; encoder
/// tick counts are not carried (the estimator does not use them).
nav_msgs::Odometry toOdomMsg(const WheelSample& s, const Calibration& c);
WheelSample fromOdomMsg(const nav_msgs::Odometry& m);

/// Colour image (CV_8UC3 BGR) -> Image "bgr8" or "rgb8"; depth (CV_16UC1 mm) -> "16UC1".
sensor_msgs::Image toColorMsg(const cv::Mat& bgr, TimeNs t_ns, const std::string& encoding);
sensor_msgs::Image toDepthMsg(const cv::Mat& depth_mm, TimeNs t_ns);
/// Image -> CV_8UC3 BGR (rgb8, bgr8, mono8 accepted). Throws std::invalid_argument naming the
/// encoding when it is unknown or the buffer size is inconsistent.
cv::Mat colorFromMsg(const sensor_msgs::Image& m);
/// CompressedImage (jpeg/png) -> CV_8UC3 BGR. Throws std::invalid_argument when undecodable.
cv::Mat colorFromCompressed(const sensor_msgs::CompressedImage& m);
/// Image "16UC1" (mm) or "32FC1" (m, NaN = invalid) -> CV_16UC1 mm. Throws on other encodings.
cv::Mat depthFromMsg(const sensor_msgs::Image& m);

/// Ground-truth pose T_w_b (time in s, rounded to ns) <-> PoseStamped in frame "world".
geometry_msgs::PoseStamped toPoseMsg(const StampedPose& p);
StampedPose fromPoseMsg(const geometry_msgs::PoseStamped& m);

}  // namespace gf::ros_interop
