// libFuzzer target: ROS 1 bag reader (gf::ros_interop::BagReader, replay-rosbag). Input = the
// bag file's bytes. The reader is driven to the end of the stream (every image decoded); the
// calibration is that of the seed bags (32x24 camera, fuzz/corpus/rosbag/), so frames of the
// seed pass the size check and mutated ones exercise it. Ground truth and GNSS topics optional.
#include "estimator/io/strict_yaml.hpp"
#include "fuzz/fuzz_util.hpp"
#include "interop/ros/bag_import.hpp"

namespace {

gf::Calibration seedCalibration() {
  gf::Calibration c;
  c.cam.width = 32;
  c.cam.height = 24;
  c.cam.fx = c.cam.fy = 20.0;
  c.cam.cx = 15.5;
  c.cam.cy = 11.5;
  return c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const gf::Calibration calib = seedCalibration();
  const std::string path = gf::fuzz::writeScratch("input.bag", gf::fuzz::asString(data, size));
  try {
    gf::ros_interop::BagReader reader(path, calib);
    gf::Measurement m;
    while (reader.next(m)) {
    }
    (void)reader.truth();
    (void)reader.stats();
  } catch (const gf::InputError&) {
  }
  return 0;
}
