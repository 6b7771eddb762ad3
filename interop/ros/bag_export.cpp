#include "interop/ros/bag_export.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <variant>

#include <nlohmann/json.hpp>
#include <rosbag/bag.h>
#include <std_msgs/String.h>

#include "estimator/io/dataset_format.hpp"
#include "estimator/io/dataset_reader.hpp"
#include "estimator/io/tum.hpp"
#include "interop/ros/gf_config.hpp"
#include "interop/ros/gnss_export.hpp"
#include "interop/ros/ros_convert.hpp"

namespace gf::ros_interop {
namespace {

namespace fs = std::filesystem;

// rosbag refuses receive times below ros::TIME_MIN (1 ns); stamps stay exact.
ros::Time bagTime(const ros::Time& stamp) { return stamp < ros::TIME_MIN ? ros::TIME_MIN : stamp; }

uint32_t compressionOf(const std::string& name) {
  if (name == "none") return rosbag::compression::Uncompressed;
  if (name == "lz4") return rosbag::compression::LZ4;
  if (name == "bz2") return rosbag::compression::BZ2;
  throw std::invalid_argument("bag compression must be none, lz4 or bz2, got '" + name + "'");
}

// Streams every measurement of the dataset into the bag in stream order.
void writeMeasurements(DatasetReader& reader, rosbag::Bag& bag, const ExportOptions& o, ExportStats& st,
                       GnssExportInfo& gnss) {
  const Calibration& c = reader.calibration();
  Measurement m;
  while (reader.next(m)) {
    if (const auto* s = std::get_if<ImuSample>(&m)) {
      const auto msg = toImuMsg(*s, c, "imu");
      bag.write(o.topics.imu, bagTime(msg.header.stamp), msg);
      ++st.imu;
    } else if (const auto* w = std::get_if<WheelSample>(&m)) {
      const auto msg = toOdomMsg(*w, c);
      bag.write(o.topics.odom, bagTime(msg.header.stamp), msg);
      ++st.odom;
    } else if (const auto* f = std::get_if<RgbdFrame>(&m)) {
      const auto rgb = toColorMsg(f->rgb, f->t_ns, o.color_encoding);
      const auto depth = toDepthMsg(f->depth, f->t_ns);  // same stamp: the node pairs within 3 ms
      bag.write(o.topics.rgb, bagTime(rgb.header.stamp), rgb);
      bag.write(o.topics.depth, bagTime(depth.header.stamp), depth);
      ++st.frames;
    } else if (const auto* g = std::get_if<GnssEpoch>(&m)) {
      writeGnssEpoch(*g, bag, o.topics, gnss);
    }
  }
}

// The body truth, and the IMU's: the generated config makes a VINS-style peer estimate the IMU
// frame (its "body"), 13 cm from ours on the catalogue robot.
void writeTruth(const DatasetReader& reader, rosbag::Bag& bag, const ExportOptions& o, ExportStats& st) {
  const std::string gt = reader.groundTruthPath();
  if (gt.empty()) return;
  const Pose T_b_i = reader.calibration().T_b_i;
  for (const StampedPose& p : readTum(gt)) {
    const auto msg = toPoseMsg(p);
    bag.write(o.topics.ground_truth, bagTime(msg.header.stamp), msg);
    const auto imu = toPoseMsg({p.t, p.T * T_b_i});
    bag.write(o.topics.ground_truth_imu, bagTime(imu.header.stamp), imu);
    ++st.truth;
  }
}

// The fault timeline and the per-frame truth labels, as their dataset files' lines, so a bag
// replay can grade what the dataset can (faults stamped at their start, labels at 1 ns: they
// are read whole before the stream).
void writeTruthFiles(const DatasetReader& reader, rosbag::Bag& bag, const ExportOptions& o, ExportStats& st) {
  const auto lines = [](const fs::path& p) {
    std::vector<std::string> out;
    std::ifstream in(p);
    for (std::string l; std::getline(in, l);)
      if (!l.empty()) out.push_back(l);
    return out;
  };
  const fs::path faults = fs::path(reader.dir()) / dataset::kFaultsFile;
  if (reader.hasFaultTimeline()) {
    // First a header line, so a timeline without faults is still a known (empty) timeline.
    const std::vector<std::string> rows = lines(faults);
    std_msgs::String head;
    head.data = nlohmann::json{{"fault_timeline", true}, {"faults", rows.size()}}.dump();
    bag.write(o.topics.faults, ros::TIME_MIN, head);
    for (std::size_t k = 0; k < rows.size(); ++k) {  // line k is reader.faults()[k] (checked there)
      std_msgs::String m;
      m.data = rows[k];
      bag.write(o.topics.faults, bagTime(toRosTime(toNs(std::max(0.0, reader.faults()[k].start_s)))), m);
      ++st.faults;
    }
  }
  const fs::path labels = fs::path(reader.dir()) / "labels.csv";
  if (fs::exists(labels))
    for (const std::string& l : lines(labels)) {
      std_msgs::String m;
      m.data = l;
      bag.write(o.topics.labels, ros::TIME_MIN, m);
      ++st.labels;
    }
}

std::string configPathFor(const fs::path& bag) {
  return (bag.parent_path() / (bag.stem().string() + "_groundfusion.yaml")).string();
}

void writeConfig(const DatasetReader& reader, const fs::path& bag, const ExportOptions& o,
                 const GnssExportInfo& gnss, ExportStats& st) {
  GroundFusionConfigOptions g;
  g.topics = o.topics;
  const fs::path out_dir = fs::absolute(bag.parent_path() / (bag.stem().string() + "_gf_output"));
  fs::create_directories(out_dir);  // the node silently drops vio.txt when it is missing
  g.output_path = out_dir.string() + "/";
  g.gnss_enable = gnss.present;
  g.wdetect = o.peer_wdetect;
  g.sets = o.peer_sets;
  if (gnss.present) {
    g.gnss_local_time_diff = gnss.gnss_local_time_diff_s;
    g.iono = gnss.iono;
  }
  st.config_path = configPathFor(bag);
  writeGroundFusionConfig(st.config_path, bag.stem().string() + "_cam.yaml", reader.calibration(), g);
}

}  // namespace

ExportStats exportDatasetToBag(const std::string& dataset_dir, const std::string& bag_path,
                               const ExportOptions& opts) {
  DatasetReader reader(dataset_dir);
  const uint32_t compression = compressionOf(opts.compression);
  if (opts.write_config) checkPeerSets(opts.peer_sets);  // a bad override writes nothing
  const fs::path bag_file = fs::absolute(bag_path);
  const std::string tmp = bag_file.string() + ".tmp";
  ExportStats st;
  GnssExportInfo gnss;
  try {
    rosbag::Bag bag;
    bag.open(tmp, rosbag::bagmode::Write);
    bag.setCompression(static_cast<rosbag::CompressionType>(compression));
    writeDatasetGnssNav(dataset_dir, opts.nav_path, bag, opts.topics, gnss);
    writeMeasurements(reader, bag, opts, st, gnss);
    writeTruth(reader, bag, opts, st);
    writeTruthFiles(reader, bag, opts, st);
    st.gnss_meas = gnss.meas;
    st.gnss_ephem = gnss.ephem;
    st.gnss_glo_ephem = gnss.glo_ephem;
    st.gnss_iono = gnss.iono_msgs;
    bag.close();
  } catch (const rosbag::BagException& e) {
    fs::remove(tmp);
    throw std::runtime_error(bag_file.string() + ": writing the bag failed: " + e.what());
  } catch (...) {
    fs::remove(tmp);
    throw;
  }
  fs::rename(tmp, bag_file);
  if (opts.write_config) writeConfig(reader, bag_file, opts, gnss, st);
  return st;
}

}  // namespace gf::ros_interop
