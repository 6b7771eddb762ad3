// Bag import: conversions, and bad bags rejected with the topic and time named (no crash).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>

#include "estimator/io/strict_yaml.hpp"
#include "interop/ros/bag_export.hpp"
#include "interop/ros/bag_import.hpp"
#include "test_bags.hpp"

namespace gf::ros_interop {
namespace {

namespace fs = std::filesystem;
using testing::smallCalibration;

// The InputError text of opening + reading `bag` to the end ("" when it reads fine).
std::string importError(const std::string& bag, const Calibration& c, const ImportOptions& o = {}) {
  try {
    BagReader r(bag, c, o);
    Measurement m;
    while (r.next(m)) {
    }
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A valid minimal bag: IMU at 200 Hz, odometry at 25 Hz, RGB-D at 10 Hz over 0.3 s.
void writeGoodStreams(rosbag::Bag& bag, const Calibration& c, bool odom = true) {
  for (TimeNs t = 5000000; t <= 300000000; t += 5000000) {
    bag.write("/camera/imu", toRosTime(t), toImuMsg(ImuSample{t, {0, 0, 0.1}, {0, 0, 9.8}}, c, "imu"));
    if (odom && t % 40000000 == 0) bag.write("/odom", toRosTime(t), toOdomMsg(WheelSample{t, 0.3, 0.1, 0, 0}, c));
    if (t % 100000000 == 0) {
      bag.write("/camera/color/image_raw", toRosTime(t), testing::colorMsg(t, c));
      bag.write("/camera/aligned_depth_to_color/image_raw", toRosTime(t), testing::depthMsg(t, c));
    }
  }
}

TEST(RosConvert, MessagesRoundTripExactly) {
  const Calibration c = smallCalibration();
  const ImuSample s{1234567890123, {0.1, -0.2, 0.3}, {1.5, -2.5, 9.75}};
  const ImuSample s2 = fromImuMsg(toImuMsg(s, c, "imu"));
  EXPECT_EQ(s2.t_ns, s.t_ns);
  EXPECT_EQ(s2.gyro, s.gyro);
  EXPECT_EQ(s2.acc, s.acc);
  const WheelSample w = fromOdomMsg(toOdomMsg(WheelSample{42, 0.51, -0.07, 1, 2}, c));
  EXPECT_EQ(w.t_ns, 42);
  EXPECT_EQ(w.v_mps, 0.51);
  EXPECT_EQ(w.omega_radps, -0.07);
  EXPECT_THROW(toRosTime(-1), std::invalid_argument);
  cv::Mat bgr(2, 3, CV_8UC3, cv::Scalar(1, 2, 3));
  const auto rgb_msg = toColorMsg(bgr, 0, "rgb8");
  EXPECT_EQ(rgb_msg.data[0], 3);  // R first
  EXPECT_EQ(cv::norm(colorFromMsg(rgb_msg), bgr, cv::NORM_INF), 0.0);
  sensor_msgs::Image f32;
  f32.width = 2;
  f32.height = 1;
  f32.encoding = "32FC1";
  f32.step = 8;
  const float z[2] = {1.2345f, std::numeric_limits<float>::quiet_NaN()};
  f32.data.assign(reinterpret_cast<const std::uint8_t*>(z), reinterpret_cast<const std::uint8_t*>(z) + 8);
  const cv::Mat mm = depthFromMsg(f32);
  EXPECT_EQ(mm.at<std::uint16_t>(0, 0), 1235);
  EXPECT_EQ(mm.at<std::uint16_t>(0, 1), 0);
  f32.encoding = "yuv422";
  EXPECT_THROW(depthFromMsg(f32), std::invalid_argument);
}

TEST(BagImport, ReadsAGoodBagInStreamOrder) {
  const std::string dir = testing::tempDir("good");
  const Calibration c = smallCalibration();
  rosbag::Bag bag(dir + "/good.bag", rosbag::bagmode::Write);
  writeGoodStreams(bag, c);
  bag.close();
  ImportOptions o;
  o.rebase_time = true;
  BagReader r(dir + "/good.bag", c, o);
  EXPECT_EQ(r.timeOrigin(), 5000000);
  Measurement m;
  TimeNs prev = -1;
  std::size_t frames = 0;
  while (r.next(m)) {
    EXPECT_GE(timeOf(m), prev);
    prev = timeOf(m);
    frames += std::holds_alternative<RgbdFrame>(m);
  }
  EXPECT_EQ(frames, 3u);
  EXPECT_EQ(r.stats().imu, 60u);
  EXPECT_EQ(r.stats().odom, 7u);
  EXPECT_TRUE(r.truth().empty());
}

TEST(BagImport, MissingTopicIsNamed) {
  const std::string dir = testing::tempDir("missing");
  const Calibration c = smallCalibration();
  rosbag::Bag bag(dir + "/b.bag", rosbag::bagmode::Write);
  writeGoodStreams(bag, c, /*odom=*/false);
  bag.close();
  const std::string e = importError(dir + "/b.bag", c);
  EXPECT_NE(e.find("topic '/odom' (nav_msgs/Odometry) not found"), std::string::npos) << e;
  EXPECT_NE(e.find("/camera/imu (sensor_msgs/Imu)"), std::string::npos) << e;
  ImportOptions o;
  o.topics.odom = "/wheel/odom";  // a configurable name that is absent too
  EXPECT_NE(importError(dir + "/b.bag", c, o).find("'/wheel/odom'"), std::string::npos);
}

TEST(BagImport, UnknownEncodingNamesTopicAndTime) {
  const std::string dir = testing::tempDir("encoding");
  const Calibration c = smallCalibration();
  rosbag::Bag bag(dir + "/b.bag", rosbag::bagmode::Write);
  writeGoodStreams(bag, c);
  bag.write("/camera/color/image_raw", toRosTime(350000000), testing::colorMsg(350000000, c, "yuv422"));
  bag.close();
  const std::string e = importError(dir + "/b.bag", c);
  EXPECT_NE(e.find("topic '/camera/color/image_raw' at 0.350000000 s"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown colour encoding 'yuv422'"), std::string::npos) << e;
}

TEST(BagImport, OutOfOrderStampsAreNamed) {
  const std::string dir = testing::tempDir("order");
  const Calibration c = smallCalibration();
  rosbag::Bag bag(dir + "/b.bag", rosbag::bagmode::Write);
  writeGoodStreams(bag, c);
  // Received last, stamped in the past: the header stamp goes backwards on the topic.
  bag.write("/camera/imu", toRosTime(400000000), toImuMsg(ImuSample{100000000, {}, {}}, c, "imu"));
  bag.close();
  const std::string e = importError(dir + "/b.bag", c);
  EXPECT_NE(e.find("topic '/camera/imu' at 0.100000000 s"), std::string::npos) << e;
  EXPECT_NE(e.find("out-of-order"), std::string::npos) << e;
}

TEST(BagImport, WrongTypeAndWrongImageSizeAreNamed) {
  const std::string dir = testing::tempDir("type");
  Calibration c = smallCalibration();
  rosbag::Bag bag(dir + "/b.bag", rosbag::bagmode::Write);
  writeGoodStreams(bag, c);
  bag.close();
  ImportOptions o;
  o.topics.imu = "/odom";
  EXPECT_NE(importError(dir + "/b.bag", c, o).find("topic '/odom' has type nav_msgs/Odometry, expected sensor_msgs/Imu"),
            std::string::npos);
  c.cam.width = 64;
  const std::string e = importError(dir + "/b.bag", c);
  EXPECT_NE(e.find("topic '/camera/color/image_raw' at 0.100000000 s: image is 32x24, the calibration says 64x24"),
            std::string::npos) << e;
}

TEST(BagImport, TruncatedBagIsAnInputErrorNotACrash) {
  const std::string dir = testing::tempDir("truncated");
  const Calibration c = smallCalibration();
  const std::string ds = testing::writeTinyDataset(dir + "/ds", c);
  exportDatasetToBag(ds, dir + "/full.bag");
  const auto size = fs::file_size(dir + "/full.bag");
  for (const double keep : {0.02, 0.3, 0.6, 0.95}) {
    fs::copy_file(dir + "/full.bag", dir + "/cut.bag", fs::copy_options::overwrite_existing);
    fs::resize_file(dir + "/cut.bag", static_cast<std::uintmax_t>(keep * double(size)));
    const std::string e = importError(dir + "/cut.bag", c);
    EXPECT_NE(e.find("cut.bag"), std::string::npos) << keep << ": " << e;
  }
  EXPECT_NE(importError(dir + "/nope.bag", c).find("cannot open the bag"), std::string::npos);
}

}  // namespace
}  // namespace gf::ros_interop
