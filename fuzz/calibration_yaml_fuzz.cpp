// libFuzzer target: calibration YAML reader (gf::loadCalibration). Input = the file's bytes.
#include "estimator/io/strict_yaml.hpp"
#include "estimator/types/calibration.hpp"
#include "fuzz/fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gf::fuzz::writeScratch("calibration.yaml", gf::fuzz::asString(data, size));
  try {
    (void)gf::loadCalibration(path);
  } catch (const gf::InputError&) {
  }
  return 0;
}
