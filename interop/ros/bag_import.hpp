// Reads a ROS 1 bag (a real robot's, or one from exportDatasetToBag) as the same time-ordered
// stream of gf::Measurement the simulator and the dataset reader produce: sorted by stamp,
// ties IMU < wheel < RGB-D < GNSS.
//
// Inputs (topic names in ImportOptions::topics): sensor_msgs/Imu, nav_msgs/Odometry (v from
// twist.linear.x, yaw rate from twist.angular.z), colour sensor_msgs/Image (rgb8, bgr8, mono8)
// or sensor_msgs/CompressedImage (jpeg/png), depth sensor_msgs/Image (16UC1 mm or 32FC1 m)
// paired with the colour frame whose stamp is within pair_tolerance_s, and optionally
// geometry_msgs/PoseStamped ground truth, the exported fault timeline and truth labels
// (std_msgs/String), and gnss_comm GNSS topics (GnssMeasMsg epochs into
// the stream, timed by their bag time; ephemerides and iono into navData()). Measurement times
// are the header stamps (minus the first stamp with rebase_time). Calibration comes from
// outside (our calibration YAML).
//
// Strict: a missing or wrongly typed topic, an unknown encoding, a stamp not after the previous
// one on its topic, an image of the wrong size or a truncated/unreadable bag throw
// gf::InputError naming the bag, the topic and the time. IMU/odometry/ground truth are read at
// construction; images are decoded one frame at a time in next().
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "estimator/gnss/ephemeris.hpp"
#include "estimator/io/dataset_reader.hpp"
#include "estimator/io/tum.hpp"
#include "estimator/types/calibration.hpp"
#include "estimator/types/measurements.hpp"
#include "interop/ros/topics.hpp"

namespace gf::ros_interop {

struct ImportOptions {
  BagTopics topics;
  double pair_tolerance_s = 0.003;  // colour/depth stamps paired within this, s (Ground-Fusion: 3 ms)
  bool rebase_time = false;         // subtract the first stamp (real bags carry Unix-epoch stamps)
  bool require_ground_truth = false;
};

struct ImportStats {
  std::size_t imu = 0, odom = 0, frames = 0, truth = 0, gnss = 0;
  std::size_t unpaired_color = 0;  // colour frames without a depth image within the tolerance
};

class BagReader {
 public:
  /// Opens `path` and reads the small topics. Throws gf::InputError.
  BagReader(const std::string& path, const Calibration& calib, const ImportOptions& opts = {});
  ~BagReader();
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

  /// Next measurement in stream order; false at the end. Throws gf::InputError.
  bool next(Measurement& m);

  const Calibration& calibration() const;
  /// Ground truth T_w_b (s on the measurement clock); empty when the topic is absent.
  const std::vector<StampedPose>& truth() const;
  /// The fault timeline of an exported bag (topics.faults); hasFaultTimeline() false when the
  /// bag has no such topic (a real robot's: the faults are unknown, not absent).
  const std::vector<DatasetFault>& faults() const;
  bool hasFaultTimeline() const;
  /// labels.csv lines of an exported bag (topics.labels: header first), empty without the topic.
  const std::vector<std::string>& labelLines() const;
  /// Ephemerides and Klobuchar parameters from the GNSS topics (empty when absent).
  const gnss::NavData& navData() const;
  /// IMU + odometry + colour messages (an upper bound of the stream length, for progress).
  std::size_t count() const;
  /// The stamp subtracted from every time (0 without rebase_time), ns.
  TimeNs timeOrigin() const;
  /// What next() has delivered so far (frames, unpaired colour frames) plus the preloaded counts.
  ImportStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gf::ros_interop
