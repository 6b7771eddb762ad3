// libFuzzer target: scenario YAML loader (gf::loadScenario), plain and with --quick (the quick:
// section merged over the rest). Input = the file's bytes.
#include "estimator/io/strict_yaml.hpp"
#include "fuzz/fuzz_util.hpp"
#include "scenarios/core/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gf::fuzz::writeScratch("scenario.yaml", gf::fuzz::asString(data, size));
  for (const bool quick : {false, true}) {
    try {
      (void)gf::loadScenario(path, quick);
    } catch (const gf::InputError&) {
    }
  }
  return 0;
}
