#include "interop/ros/ros_convert.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace gf::ros_interop {
namespace {

constexpr TimeNs kNsPerSec = 1000000000;

// Copies a cv::Mat's pixel rows into a ROS image buffer (rows may be padded in the Mat).
void fillImage(sensor_msgs::Image& m, const cv::Mat& img, const std::string& encoding) {
  m.height = static_cast<std::uint32_t>(img.rows);
  m.width = static_cast<std::uint32_t>(img.cols);
  m.encoding = encoding;
  m.is_bigendian = 0;
  m.step = static_cast<std::uint32_t>(img.cols * img.elemSize());
  m.data.resize(std::size_t(m.step) * m.height);
  for (int r = 0; r < img.rows; ++r) std::memcpy(&m.data[std::size_t(r) * m.step], img.ptr(r), m.step);
}

// A cv::Mat view of a ROS image buffer after checking its size (no copy).
cv::Mat viewImage(const sensor_msgs::Image& m, int type) {
  const std::size_t row = std::size_t(m.width) * CV_ELEM_SIZE(type);
  if (m.step < row || m.data.size() < std::size_t(m.step) * m.height || m.height == 0 || m.width == 0)
    throw std::invalid_argument(fmt::format("image {}x{} '{}': step {} / {} bytes do not hold the pixels",
                                            m.width, m.height, m.encoding, m.step, m.data.size()));
  if (m.is_bigendian && CV_ELEM_SIZE1(type) > 1)
    throw std::invalid_argument("big-endian image data is not supported");
  return cv::Mat(int(m.height), int(m.width), type, const_cast<std::uint8_t*>(m.data.data()), m.step);
}

void setDiagonal(boost::array<double, 9>& cov, double v) {
  cov.fill(0.0);
  cov[0] = cov[4] = cov[8] = v;
}

}  // namespace

ros::Time toRosTime(TimeNs t_ns) {
  if (t_ns < 0) throw std::invalid_argument(fmt::format("time {} ns is negative: not a ROS time", t_ns));
  return ros::Time(static_cast<std::uint32_t>(t_ns / kNsPerSec), static_cast<std::uint32_t>(t_ns % kNsPerSec));
}

TimeNs fromRosTime(const ros::Time& t) { return TimeNs(t.sec) * kNsPerSec + TimeNs(t.nsec); }

std::string formatStamp(const ros::Time& t) { return fmt::format("{}.{:09d} s", t.sec, t.nsec); }

sensor_msgs::Imu toImuMsg(const ImuSample& s, const Calibration& c, const std::string& frame_id) {
  sensor_msgs::Imu m;
  m.header.stamp = toRosTime(s.t_ns);
  m.header.frame_id = frame_id;
  m.orientation.w = 1.0;
  m.orientation_covariance.fill(0.0);
  m.orientation_covariance[0] = -1.0;  // REP 145: no orientation estimate
  m.angular_velocity.x = s.gyro.x();
  m.angular_velocity.y = s.gyro.y();
  m.angular_velocity.z = s.gyro.z();
  m.linear_acceleration.x = s.acc.x();
  m.linear_acceleration.y = s.acc.y();
  m.linear_acceleration.z = s.acc.z();
  // Discrete-time variance of one sample: density^2 * rate.
  setDiagonal(m.angular_velocity_covariance, c.gyr_n * c.gyr_n * c.imu_rate_hz);
  setDiagonal(m.linear_acceleration_covariance, c.acc_n * c.acc_n * c.imu_rate_hz);
  return m;
}

ImuSample fromImuMsg(const sensor_msgs::Imu& m) {
  ImuSample s;
  s.t_ns = fromRosTime(m.header.stamp);
  s.gyro = {m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z};
  s.acc = {m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z};
  return s;
}

nav_msgs::Odometry toOdomMsg(const WheelSample& s, const Calibration& c) {
  nav_msgs::Odometry m;
  m.header.stamp = toRosTime(s.t_ns);
  m.header.frame_id = "odom";
  m.child_frame_id = "base_link";
  m.pose.pose.orientation.w = 1.0;
  m.twist.twist.linear.x = s.v_mps;
  m.twist.twist.angular.z = s.omega_radps;
  m.twist.covariance.fill(0.0);
  m.twist.covariance[0] = c.wheel_v_n * c.wheel_v_n;   // (vx, vx)
  m.twist.covariance[35] = c.wheel_w_n * c.wheel_w_n;  // (wz, wz)
  return m;
}

WheelSample fromOdomMsg(const nav_msgs::Odometry& m) {
  WheelSample s;
  s.t_ns = fromRosTime(m.header.stamp);
  s.v_mps = m.twist.twist.linear.x;
  s.omega_radps = m.twist.twist.angular.z;
  return s;
}

sensor_msgs::Image toColorMsg(const cv::Mat& bgr, TimeNs t_ns, const std::string& encoding) {
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("colour image must be CV_8UC3");
  if (encoding != "bgr8" && encoding != "rgb8")
    throw std::invalid_argument("colour encoding must be bgr8 or rgb8, got '" + encoding + "'");
  sensor_msgs::Image m;
  m.header.stamp = toRosTime(t_ns);
  m.header.frame_id = "camera_color_optical_frame";
  if (encoding == "bgr8") {
    fillImage(m, bgr, encoding);
  } else {
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    fillImage(m, rgb, encoding);
  }
  return m;
}

sensor_msgs::Image toDepthMsg(const cv::Mat& depth_mm, TimeNs t_ns) {
  if (depth_mm.type() != CV_16UC1) throw std::invalid_argument("depth image must be CV_16UC1 (mm)");
  sensor_msgs::Image m;
  m.header.stamp = toRosTime(t_ns);
  m.header.frame_id = "camera_color_optical_frame";  // registered to colour
  fillImage(m, depth_mm, "16UC1");
  return m;
}

cv::Mat colorFromMsg(const sensor_msgs::Image& m) {
  cv::Mat out;
  if (m.encoding == "bgr8") {
    viewImage(m, CV_8UC3).copyTo(out);
  } else if (m.encoding == "rgb8") {
    cv::cvtColor(viewImage(m, CV_8UC3), out, cv::COLOR_RGB2BGR);
  } else if (m.encoding == "mono8" || m.encoding == "8UC1") {
    cv::cvtColor(viewImage(m, CV_8UC1), out, cv::COLOR_GRAY2BGR);
  } else {
    throw std::invalid_argument("unknown colour encoding '" + m.encoding + "' (expected rgb8, bgr8 or mono8)");
  }
  return out;
}

cv::Mat colorFromCompressed(const sensor_msgs::CompressedImage& m) {
  cv::Mat out;
  if (!m.data.empty()) out = cv::imdecode(m.data, cv::IMREAD_COLOR);
  if (out.empty() || out.type() != CV_8UC3)
    throw std::invalid_argument("compressed image (format '" + m.format + "') cannot be decoded");
  return out;
}

cv::Mat depthFromMsg(const sensor_msgs::Image& m) {
  cv::Mat out;
  if (m.encoding == "16UC1" || m.encoding == "mono16") {
    viewImage(m, CV_16UC1).copyTo(out);
  } else if (m.encoding == "32FC1") {
    const cv::Mat f = viewImage(m, CV_32FC1);
    out.create(f.size(), CV_16UC1);
    for (int r = 0; r < f.rows; ++r)
      for (int col = 0; col < f.cols; ++col) {
        const float z = f.at<float>(r, col);  // m
        const bool ok = std::isfinite(z) && z > 0.f && z < 65.535f;
        out.at<std::uint16_t>(r, col) = ok ? static_cast<std::uint16_t>(std::lround(z * 1000.f)) : 0;
      }
  } else {
    throw std::invalid_argument("unknown depth encoding '" + m.encoding + "' (expected 16UC1 mm or 32FC1 m)");
  }
  return out;
}

geometry_msgs::PoseStamped toPoseMsg(const StampedPose& p) {
  geometry_msgs::PoseStamped m;
  m.header.stamp = toRosTime(toNs(p.t));
  m.header.frame_id = "world";
  m.pose.position.x = p.T.p.x();
  m.pose.position.y = p.T.p.y();
  m.pose.position.z = p.T.p.z();
  m.pose.orientation.x = p.T.q.x();
  m.pose.orientation.y = p.T.q.y();
  m.pose.orientation.z = p.T.q.z();
  m.pose.orientation.w = p.T.q.w();
  return m;
}

StampedPose fromPoseMsg(const geometry_msgs::PoseStamped& m) {
  StampedPose p;
  p.t = toSec(fromRosTime(m.header.stamp));
  const auto& o = m.pose.orientation;
  p.T = Pose(Eigen::Quaterniond(o.w, o.x, o.y, o.z), {m.pose.position.x, m.pose.position.y, m.pose.position.z});
  return p;
}

}  // namespace gf::ros_interop
