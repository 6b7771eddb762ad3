// libFuzzer target: dataset folder reader (gf::DatasetReader: dataset.json, imu.csv, wheel.csv,
// rgbd.csv with its PNG names, faults.jsonl, gnss/epochs.csv) and gf::dataset::parseImageName.
//
// Input: sections separated by lines "=====": dataset.json, imu.csv, wheel.csv, rgbd.csv,
// faults.jsonl, gnss/epochs.csv (missing sections = absent files). calibration.yaml is fixed
// (valid), and empty placeholder images rgb|depth|segment/{0,67000000}.png exist, so index rows
// can name them (they fail to decode, which next() must report as InputError).
#include <filesystem>

#include "estimator/io/dataset_format.hpp"
#include "estimator/io/dataset_reader.hpp"
#include "estimator/io/strict_yaml.hpp"
#include "fuzz/fuzz_util.hpp"

namespace {

namespace fs = std::filesystem;

constexpr const char* kCalibration = R"(camera: {width: 160, height: 120, fx: 100, fy: 100, cx: 79.5, cy: 59.5}
T_imu_cam: {t: [0, 0, 0], q_xyzw: [0, 0, 0, 1]}
T_imu_wheel: {t: [0, 0, 0], q_xyzw: [0, 0, 0, 1]}
)";

/// The scratch dataset folder with the fixed files; data files are rewritten per input.
const std::string& datasetDir() {
  static const std::string dir = [] {
    const std::string d = gf::fuzz::scratchDir() + "/ds";
    fs::create_directories(fs::path(d) / "gnss");
    for (const char* sub : {"rgb", "depth", "segment"}) {
      fs::create_directories(fs::path(d) / sub);
      for (const char* name : {"0.png", "67000000.png"}) gf::fuzz::writeScratch(std::string("ds/") + sub + "/" + name, "");
    }
    gf::fuzz::writeScratch("ds/calibration.yaml", kCalibration);
    return d;
  }();
  return dir;
}

void writeSections(const std::vector<std::string>& parts) {
  static const char* kFiles[] = {"dataset.json", "imu.csv",      "wheel.csv",
                                 "rgbd.csv",     "faults.jsonl", "gnss/epochs.csv"};
  for (std::size_t i = 0; i < 6; ++i) {
    const fs::path p = fs::path(datasetDir()) / kFiles[i];
    if (i < parts.size())
      gf::fuzz::writeScratch(std::string("ds/") + kFiles[i], parts[i]);
    else
      fs::remove(p);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input = gf::fuzz::asString(data, size);
  const std::vector<std::string> parts = gf::fuzz::splitSections(input, "=====");
  gf::TimeNs t = 0;
  (void)gf::dataset::parseImageName(parts[0].substr(0, parts[0].find('\n')), t);
  writeSections(parts);
  try {
    gf::DatasetReader r(datasetDir());
    gf::Measurement m;
    while (r.next(m)) {
    }
  } catch (const gf::InputError&) {
  }
  return 0;
}
