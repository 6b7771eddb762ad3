// Test helpers: a tiny synthetic dataset (seeded) and hand-made bags for the bag-reader tests.
#pragma once

#include <filesystem>
#include <random>
#include <string>

#include <rosbag/bag.h>
#include <sensor_msgs/Image.h>

#include "estimator/types/calibration.hpp"
#include "interop/ros/ros_convert.hpp"
#include "sim/dataset/dataset_writer.hpp"

namespace gf::ros_interop::testing {

inline std::string tempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("gf_ros_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

inline Calibration smallCalibration() {
  Calibration c;
  c.cam.width = 32;
  c.cam.height = 24;
  c.cam.fx = c.cam.fy = 30.0;
  c.cam.cx = 15.5;
  c.cam.cy = 11.5;
  c.T_i_c = Pose(Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5), {0.22, -0.02, 0.1});
  c.T_i_o = Pose(Eigen::Quaterniond::Identity(), {0.05, -0.02, -0.12});
  return c;
}

inline RgbdFrame randomFrame(TimeNs t, const Calibration& c, std::mt19937_64& rng) {
  RgbdFrame f;
  f.t_ns = t;
  f.rgb.create(c.cam.height, c.cam.width, CV_8UC3);
  f.depth.create(c.cam.height, c.cam.width, CV_16UC1);
  std::uniform_int_distribution<int> px(0, 255), mm(0, 9000);
  for (int r = 0; r < c.cam.height; ++r)
    for (int col = 0; col < c.cam.width; ++col) {
      f.rgb.at<cv::Vec3b>(r, col) = cv::Vec3b(px(rng), px(rng), px(rng));
      f.depth.at<std::uint16_t>(r, col) = static_cast<std::uint16_t>(mm(rng));
    }
  return f;
}

/// 1 s of data: IMU 200 Hz, wheel 25 Hz, RGB-D 10 Hz (tie at t = 0 and every 40/100 ms), truth.
inline std::string writeTinyDataset(const std::string& dir, const Calibration& c) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> n(0.0, 1.0);
  sim::DatasetWriter w(dir, c);
  std::vector<sim::TruthSample> truth;
  for (TimeNs t = 0; t <= 1000000000; t += 5000000) {
    w.write(Measurement(ImuSample{t, {n(rng), n(rng), n(rng)}, {n(rng), n(rng), 9.81 + n(rng)}}));
    if (t % 40000000 == 0) w.write(Measurement(WheelSample{t, 0.5 + 0.1 * n(rng), 0.2 * n(rng), t / 1000, t / 900}));
    if (t % 100000000 == 0) w.write(Measurement(randomFrame(t, c, rng)));
    if (t % 10000000 == 0) {
      sim::TruthSample s;
      s.t_ns = t;
      s.T_w_b = Pose(Eigen::Quaterniond(1.0, 0.0, 0.0, 0.01 * toSec(t)), {toSec(t) * 0.5, 0.0, 0.08});
      truth.push_back(s);
    }
  }
  w.writeTruth(truth);
  w.finish();
  return dir;
}

/// A colour image message of the calibration's size (bgr8 unless told).
inline sensor_msgs::Image colorMsg(TimeNs t, const Calibration& c, const std::string& enc = "bgr8") {
  cv::Mat img(c.cam.height, c.cam.width, CV_8UC3, cv::Scalar(10, 20, 30));
  auto m = toColorMsg(img, t, "bgr8");
  m.encoding = enc;
  return m;
}

inline sensor_msgs::Image depthMsg(TimeNs t, const Calibration& c) {
  return toDepthMsg(cv::Mat(c.cam.height, c.cam.width, CV_16UC1, cv::Scalar(1500)), t);
}

}  // namespace gf::ros_interop::testing
