// Helpers shared by the libFuzzer targets (fuzz/*_fuzz.cpp).
//
// Contract under test (issue #13): every reader of outside data either returns or throws
// gf::InputError (file, line/record, what was expected). Any other exception escapes the
// target and libFuzzer reports it as a crash, as it does for ASan/UBSan findings, hangs (-timeout)
// and large allocations (-malloc_limit_mb / -rss_limit_mb).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace gf::fuzz {

/// A per-process scratch folder in /dev/shm (RAM), created on first use.
inline const std::string& scratchDir() {
  static const std::string dir = [] {
    const std::string d = "/dev/shm/gf_fuzz_" + std::to_string(::getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// Writes `bytes` to scratchDir()/name (replacing it) and returns the path.
inline std::string writeScratch(const std::string& name, const std::string& bytes) {
  const std::string path = scratchDir() + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(),
                                                                static_cast<std::streamsize>(bytes.size()));
  return path;
}

inline std::string asString(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Splits `s` at lines equal to `sep` ("=====" in the dataset corpus).
inline std::vector<std::string> splitSections(const std::string& s, const std::string& sep) {
  std::vector<std::string> out(1);
  std::size_t pos = 0;
  while (pos <= s.size()) {
    const std::size_t nl = s.find('\n', pos);
    const std::string line = s.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    if (line == sep) {
      out.emplace_back();
    } else {
      out.back() += line;
      if (nl != std::string::npos) out.back() += '\n';
    }
    if (nl == std::string::npos) break;
    pos = nl + 1;
  }
  return out;
}

}  // namespace gf::fuzz
