#include "interop/ros/bag_export.hpp"

#include <filesystem>
#include <stdexcept>
#include <variant>

#include <rosbag/bag.h>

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

void writeTruth(const DatasetReader& reader, rosbag::Bag& bag, const ExportOptions& o, ExportStats& st) {
  const std::string gt = reader.groundTruthPath();
  if (gt.empty()) return;
  for (const StampedPose& p : readTum(gt)) {
    const auto msg = toPoseMsg(p);
    bag.write(o.topics.ground_truth, bagTime(msg.header.stamp), msg);
    ++st.truth;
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
