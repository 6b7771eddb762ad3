// libFuzzer target: RINEX 2/3 navigation reader (gf::gnss::readRinexNav, stream overload).
#include <sstream>

#include "estimator/gnss/rinex_nav.hpp"
#include "fuzz/fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(gf::fuzz::asString(data, size));
  try {
    (void)gf::gnss::readRinexNav(in, "fuzz.nav");
  } catch (const gf::InputError&) {  // RinexError derives from InputError
  }
  return 0;
}
