// Where the GNSS tests find the real files: ../shared/data/gnss next to the source root, or
// the copies shipped in assets/gnss. Tests that need a file that is absent GTEST_SKIP().
#pragma once

#include <fstream>
#include <string>

namespace gf::gnss::test {

inline std::string sharedGnssFile(const std::string& name) {
  return std::string(GF_TEST_DATA_DIR "/../shared/data/gnss/") + name;
}
inline std::string assetGnssFile(const std::string& name) {
  return std::string(GF_TEST_DATA_DIR "/assets/gnss/") + name;
}
inline bool fileExists(const std::string& path) { return std::ifstream(path).good(); }

// Known station positions (ECEF, m) documented by the data's source repository.
constexpr double kSeptX = -3962108.673, kSeptY = 3381309.574, kSeptZ = 3668678.638;
constexpr double kBaseX = -3959400.631, kBaseY = 3385704.533, kBaseZ = 3667523.111;

}  // namespace gf::gnss::test

#define GF_REQUIRE_FILE(path)                                             \
  do {                                                                    \
    if (!::gf::gnss::test::fileExists(path)) GTEST_SKIP() << "missing test data: " << (path); \
  } while (0)
