// libFuzzer target: TUM trajectory reader (gf::readTum). Input = the file's bytes.
#include "estimator/io/strict_yaml.hpp"
#include "estimator/io/tum.hpp"
#include "fuzz/fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gf::fuzz::writeScratch("traj.tum", gf::fuzz::asString(data, size));
  try {
    (void)gf::readTum(path);
  } catch (const gf::InputError&) {
  }
  return 0;
}
