// ROS topic names of the bag interop. Defaults are the topics Ground-Fusion's own configs
// (groundchallenge.yaml / m2dgrp.yaml) and GVINS' ublox_driver use, so exported bags play
// straight into those nodes; every name can be changed for import of other robots' bags.
#pragma once

#include <string>

namespace gf::ros_interop {

struct BagTopics {
  std::string rgb = "/camera/color/image_raw";                     // sensor_msgs/Image (rgb8|bgr8) or CompressedImage
  std::string depth = "/camera/aligned_depth_to_color/image_raw";  // sensor_msgs/Image 16UC1 mm (or 32FC1 m), registered to rgb
  std::string imu = "/camera/imu";                                  // sensor_msgs/Imu, IMU frame
  std::string odom = "/odom";                 // nav_msgs/Odometry: twist.linear.x m/s, twist.angular.z rad/s
  std::string ground_truth = "/ground_truth/pose";                  // geometry_msgs/PoseStamped, T_w_b
  std::string ground_truth_imu = "/ground_truth/imu_pose";          // PoseStamped, T_w_i: the frame a VINS-style peer outputs
  std::string faults = "/groundfusion/faults";  // std_msgs/String: {"fault_timeline":true,"faults":N}, then one faults.jsonl line per fault (stamp = start)
  std::string labels = "/groundfusion/labels";  // std_msgs/String, labels.csv: its header line, then one row per camera frame
  std::string gnss_meas = "/ublox_driver/range_meas";               // gnss_comm/GnssMeasMsg
  std::string gnss_ephem = "/ublox_driver/ephem";                   // gnss_comm/GnssEphemMsg (GPS, Galileo, BeiDou)
  std::string gnss_glo_ephem = "/ublox_driver/glo_ephem";           // gnss_comm/GnssGloEphemMsg
  std::string gnss_iono = "/ublox_driver/iono_params";              // gnss_comm/StampedFloat64Array (8 Klobuchar numbers)
};

}  // namespace gf::ros_interop
