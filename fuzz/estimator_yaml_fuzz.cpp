// libFuzzer target: estimator options YAML (gf::loadEstimatorOptions, then gf::validate, whose
// documented error is std::invalid_argument). Input = the file's bytes.
#include <stdexcept>

#include "estimator/backend/estimator_options.hpp"
#include "estimator/io/strict_yaml.hpp"
#include "fuzz/fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gf::fuzz::writeScratch("estimator.yaml", gf::fuzz::asString(data, size));
  try {
    const gf::EstimatorOptions o = gf::loadEstimatorOptions(path);
    (void)gf::toJson(o);
    gf::validate(o);
  } catch (const gf::InputError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
