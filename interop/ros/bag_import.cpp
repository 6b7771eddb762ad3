#include "interop/ros/bag_import.hpp"

#include <algorithm>
#include <optional>
#include <utility>

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/String.h>

#include "interop/ros/bag_check.hpp"
#include "interop/ros/bag_detail.hpp"
#include "interop/ros/bag_frames.hpp"
#include "interop/ros/bag_gnss_import.hpp"
#include "interop/ros/ros_convert.hpp"

namespace gf::ros_interop {

struct BagReader::Impl {
  std::string name;
  Calibration calib;
  ImportOptions opts;
  rosbag::Bag bag;
  std::vector<ImuSample> imu;
  std::vector<WheelSample> wheel;
  std::vector<StampedPose> truth;
  std::vector<DatasetFault> faults;
  bool has_faults = false;
  std::vector<std::string> label_lines;
  std::vector<GnssEpoch> gnss;
  gnss::NavData nav;
  std::unique_ptr<detail::FrameStream> frames;
  std::optional<RgbdFrame> next_frame;  // decoded, not yet delivered
  std::size_t i_imu = 0, i_wheel = 0, i_gnss = 0, delivered_frames = 0;
  TimeNs origin = 0;

  void open(const std::string& path);
  void readSmallTopics();
  void readTruthTopics();
  void rebase();
  void pullFrame();
};

void BagReader::Impl::open(const std::string& path) {
  checkBagStructure(path);  // rosbag trusts record lengths (huge allocations, reads past the end)
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const std::exception& e) {
    throw InputError(path + ": cannot open the bag (missing, truncated or not a ROS 1 bag?): " + e.what());
  }
}

void BagReader::Impl::readSmallTopics() {
  const BagTopics& t = opts.topics;
  detail::requireTopic(bag, name, t.imu, {"sensor_msgs/Imu"});
  detail::requireTopic(bag, name, t.odom, {"nav_msgs/Odometry"});
  detail::forEachMessage<sensor_msgs::Imu>(bag, name, t.imu, [&](const sensor_msgs::Imu& m) {
    imu.push_back(fromImuMsg(m));
  });
  detail::forEachMessage<nav_msgs::Odometry>(bag, name, t.odom, [&](const nav_msgs::Odometry& m) {
    wheel.push_back(fromOdomMsg(m));
  });
  gnss = detail::readGnssEpochs(bag, name, t);
  nav = detail::readGnssNav(bag, name, t);
  readTruthTopics();
  if (!opts.require_ground_truth && detail::topicType(bag, name, t.ground_truth).empty()) return;
  detail::requireTopic(bag, name, t.ground_truth, {"geometry_msgs/PoseStamped"});
  detail::forEachMessage<geometry_msgs::PoseStamped>(bag, name, t.ground_truth,
                                                     [&](const geometry_msgs::PoseStamped& m) {
                                                       truth.push_back(fromPoseMsg(m));
                                                     });
}

// The exported fault timeline and truth labels (std_msgs/String lines of faults.jsonl and
// labels.csv), when the bag has them.
void BagReader::Impl::readTruthTopics() {
  const BagTopics& t = opts.topics;
  if (!detail::topicType(bag, name, t.faults).empty()) {
    detail::requireTopic(bag, name, t.faults, {"std_msgs/String"});
    has_faults = true;
    bool header = true;  // the export's first line: {"fault_timeline": true, "faults": N}
    detail::forEachMessage<std_msgs::String>(bag, name, t.faults, [&](const std_msgs::String& m) {
      if (std::exchange(header, false) && m.data.find("\"fault_timeline\"") != std::string::npos) return;
      faults.push_back(parseFaultLine(m.data, name + ": topic '" + t.faults + "': "));
    });
  }
  if (!detail::topicType(bag, name, t.labels).empty()) {
    detail::requireTopic(bag, name, t.labels, {"std_msgs/String"});
    detail::forEachMessage<std_msgs::String>(bag, name, t.labels,
                                             [&](const std_msgs::String& m) { label_lines.push_back(m.data); });
  }
}

// Subtracts the first stamp of the IMU, odometry and colour streams from every time.
void BagReader::Impl::rebase() {
  TimeNs t0 = next_frame ? next_frame->t_ns : INT64_MAX;
  if (!imu.empty()) t0 = std::min(t0, imu.front().t_ns);
  if (!wheel.empty()) t0 = std::min(t0, wheel.front().t_ns);
  if (t0 == INT64_MAX) return;
  origin = t0;
  for (auto& s : imu) s.t_ns -= origin;
  for (auto& s : wheel) s.t_ns -= origin;
  for (auto& e : gnss) e.t_ns -= origin;
  for (auto& p : truth) p.t = toSec(toNs(p.t) - origin);
  for (auto& f : faults) f.start_s -= toSec(origin), f.end_s -= toSec(origin);
  if (next_frame) next_frame->t_ns -= origin;
}

void BagReader::Impl::pullFrame() {
  next_frame = frames->next();
  if (next_frame) next_frame->t_ns -= origin;
}

BagReader::BagReader(const std::string& path, const Calibration& calib, const ImportOptions& opts)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.name = path;
  d.calib = calib;
  d.opts = opts;
  d.open(path);
  d.readSmallTopics();
  d.frames = std::make_unique<detail::FrameStream>(d.bag, path, opts.topics.rgb, opts.topics.depth, calib.cam,
                                                   opts.pair_tolerance_s);
  d.next_frame = d.frames->next();
  if (opts.rebase_time) d.rebase();
}

BagReader::~BagReader() = default;

bool BagReader::next(Measurement& m) {
  Impl& d = *impl_;
  const auto at = [](bool has, TimeNs t) { return has ? t : INT64_MAX; };
  const bool has_imu = d.i_imu < d.imu.size(), has_wheel = d.i_wheel < d.wheel.size();
  const bool has_gnss = d.i_gnss < d.gnss.size();
  const TimeNs t_imu = at(has_imu, has_imu ? d.imu[d.i_imu].t_ns : 0);
  const TimeNs t_wheel = at(has_wheel, has_wheel ? d.wheel[d.i_wheel].t_ns : 0);
  const TimeNs t_frame = at(bool(d.next_frame), d.next_frame ? d.next_frame->t_ns : 0);
  const TimeNs t_gnss = at(has_gnss, has_gnss ? d.gnss[d.i_gnss].t_ns : 0);
  // Ties: IMU < wheel < RGB-D < GNSS (the dataset's and the simulator's order).
  if (has_imu && t_imu <= t_wheel && t_imu <= t_frame && t_imu <= t_gnss) {
    m = d.imu[d.i_imu++];
  } else if (has_wheel && t_wheel <= t_frame && t_wheel <= t_gnss) {
    m = d.wheel[d.i_wheel++];
  } else if (d.next_frame && t_frame <= t_gnss) {
    m = std::move(*d.next_frame);
    ++d.delivered_frames;
    d.pullFrame();
  } else if (has_gnss) {
    m = d.gnss[d.i_gnss++];
  } else {
    return false;
  }
  return true;
}

const Calibration& BagReader::calibration() const { return impl_->calib; }
const std::vector<StampedPose>& BagReader::truth() const { return impl_->truth; }
const std::vector<DatasetFault>& BagReader::faults() const { return impl_->faults; }
bool BagReader::hasFaultTimeline() const { return impl_->has_faults; }
const std::vector<std::string>& BagReader::labelLines() const { return impl_->label_lines; }
const gnss::NavData& BagReader::navData() const { return impl_->nav; }
std::size_t BagReader::count() const {
  return impl_->imu.size() + impl_->wheel.size() + impl_->gnss.size() + impl_->frames->colorCount();
}
TimeNs BagReader::timeOrigin() const { return impl_->origin; }

ImportStats BagReader::stats() const {
  ImportStats s;
  s.imu = impl_->imu.size();
  s.odom = impl_->wheel.size();
  s.truth = impl_->truth.size();
  s.gnss = impl_->gnss.size();
  s.frames = impl_->delivered_frames;
  s.unpaired_color = impl_->frames->unpaired();
  return s;
}

}  // namespace gf::ros_interop
