// libFuzzer target: RINEX 2/3 observation reader (gf::gnss::readRinexObs, stream overload).
#include <sstream>

#include "estimator/gnss/rinex_obs.hpp"
#include "fuzz/fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(gf::fuzz::asString(data, size));
  try {
    (void)gf::gnss::readRinexObs(in, "fuzz.obs");
  } catch (const gf::InputError&) {  // RinexError derives from InputError
  }
  return 0;
}
