#include "scenarios/core/data_paths.hpp"

#include <cstdlib>
#include <filesystem>

#include "estimator/io/strict_yaml.hpp"

namespace gf {
namespace fs = std::filesystem;

std::string dataRoot() {
  if (const char* env = std::getenv("GF_DATA_DIR"); env && *env) {
    if (fs::is_directory(fs::path(env) / "assets")) return env;
    throw InputError(std::string("GF_DATA_DIR=") + env + ": no assets/ folder there");
  }
  for (const char* cand : {GF_SOURCE_DATA_DIR, GF_INSTALL_DATA_DIR})
    if (fs::is_directory(fs::path(cand) / "assets")) return cand;
  throw InputError(std::string("cannot find assets/: looked in ") + GF_SOURCE_DATA_DIR + " and " +
                   GF_INSTALL_DATA_DIR + " (set GF_DATA_DIR)");
}

std::string assetPath(const std::string& rel) {
  return (fs::path(dataRoot()) / "assets" / rel).string();
}

}  // namespace gf
