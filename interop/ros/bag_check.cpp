#include "interop/ros/bag_check.hpp"

#include <cstring>
#include <fstream>
#include <map>

#include "estimator/io/strict_yaml.hpp"

namespace gf::ros_interop {
namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr std::size_t kMagicLen = sizeof(kMagic) - 1;
constexpr std::uint8_t kOpChunk = 0x05, kOpBagHeader = 0x03;

/// Bytes of the bag file (read with seeks: real bags are GBs) or of one chunk in memory.
struct Source {
  std::ifstream* file = nullptr;
  const std::string* mem = nullptr;
  std::string read(std::size_t at, std::size_t n) const {  // [at, at + n) lies inside
    if (mem) return mem->substr(at, n);
    std::string out(n, '\0');
    file->clear();
    file->seekg(static_cast<std::streamoff>(at));
    file->read(out.data(), static_cast<std::streamsize>(n));
    return out;
  }
};

struct Reader {
  const std::string& path;
  std::uint64_t file_size;
  const BagCheckLimits& lim;

  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    throw InputError(path + ": byte " + std::to_string(at) + ": corrupt ROS bag: " + what);
  }
  std::uint32_t u32(const Source& src, std::size_t at, std::size_t end) const {
    if (at + 4 > end) fail(at, "expected a 4-byte length, found the end of the record");
    return u32of(src.read(at, 4), 0);
  }
  static std::uint32_t u32of(const std::string& b, std::size_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, b.data() + at, 4);  // little endian (x86; the format's byte order)
    return v;
  }
  /// Header fields "name=value" of the header bytes h (at: its offset, for messages).
  std::map<std::string, std::string> fields(const std::string& h, std::size_t at0) const {
    std::map<std::string, std::string> f;
    std::size_t at = 0;
    const std::size_t end = h.size();
    while (at < end) {
      if (at + 4 > end) fail(at0 + at, "expected a 4-byte field length, found the end of the header");
      const std::uint32_t len = u32of(h, at);
      if (len > end - at - 4) fail(at0 + at, "header field of " + std::to_string(len) + " bytes overruns its header");
      const char* s = h.data() + at + 4;
      const void* eq = std::memchr(s, '=', len);
      if (!eq) fail(at0 + at, "expected a header field 'name=value'");
      const std::size_t n = std::size_t(static_cast<const char*>(eq) - s);
      f[std::string(s, n)] = std::string(s + n + 1, len - n - 1);
      at += 4 + std::size_t(len);
    }
    return f;
  }
  std::uint64_t number(const std::map<std::string, std::string>& f, const char* key, std::size_t bytes,
                       std::size_t at) const {
    const auto it = f.find(key);
    if (it == f.end() || it->second.size() != bytes)
      fail(at, std::string("expected a ") + std::to_string(bytes) + "-byte header field '" + key + "'");
    std::uint64_t v = 0;
    std::memcpy(&v, it->second.data(), bytes);
    return v;
  }
  void chunk(const Source& src, const std::map<std::string, std::string>& f, std::size_t at,
             std::size_t data, std::uint32_t len) const;
  void bagHeader(const std::map<std::string, std::string>& f, std::size_t at) const;
  void records(const Source& src, std::size_t at, std::size_t end, bool top) const;
};

void Reader::chunk(const Source& src, const std::map<std::string, std::string>& f, std::size_t at,
                   std::size_t data, std::uint32_t len) const {
  const std::uint64_t size = number(f, "size", 4, at);
  const auto c = f.find("compression");
  if (c == f.end()) fail(at, "chunk without 'compression'");
  if (c->second == "none") {
    if (size != len) fail(at, "uncompressed chunk: 'size' differs from its data length");
    if (len > lim.max_chunk_bytes) fail(at, "chunk of " + std::to_string(len) + " bytes");
    const std::string bytes = src.read(data, len);  // offsets below are within the chunk
    records(Source{nullptr, &bytes}, 0, len, false);
  } else if (c->second == "lz4" || c->second == "bz2") {
    if (size > lim.max_chunk_bytes || size > std::uint64_t(lim.max_ratio) * len + 65536)
      fail(at, "compressed chunk of " + std::to_string(len) + " bytes claims " + std::to_string(size) +
                   " bytes uncompressed");
  } else {
    fail(at, "unknown chunk compression '" + c->second + "' (expected none, lz4 or bz2)");
  }
}

void Reader::bagHeader(const std::map<std::string, std::string>& f, std::size_t at) const {
  const std::uint64_t index = number(f, "index_pos", 8, at);
  if (index > file_size) fail(at, "index_pos " + std::to_string(index) + " is past the end of the file");
  for (const char* k : {"conn_count", "chunk_count"})
    if (number(f, k, 4, at) > file_size / 8) fail(at, std::string("implausible ") + k);
}

void Reader::records(const Source& src, std::size_t at, std::size_t end, bool top) const {
  while (at < end) {
    const std::size_t rec = at;
    const std::uint32_t hlen = u32(src, at, end);
    if (hlen > end - at - 4) fail(rec, "record header of " + std::to_string(hlen) + " bytes overruns the file");
    const auto f = fields(src.read(at + 4, hlen), at + 4);
    at += 4 + std::size_t(hlen);
    const std::uint32_t dlen = u32(src, at, end);
    if (dlen > end - at - 4) fail(at, "record data of " + std::to_string(dlen) + " bytes overruns the file");
    const auto op = f.find("op");
    if (op == f.end() || op->second.size() != 1) fail(rec, "record without a 1-byte 'op' field");
    const auto code = static_cast<std::uint8_t>(op->second[0]);
    if (code == kOpChunk && !top) fail(rec, "chunk inside a chunk");
    if (code == kOpChunk) chunk(src, f, rec, at + 4, dlen);
    if (code == kOpBagHeader) bagHeader(f, rec);
    at += 4 + std::size_t(dlen);
  }
}

}  // namespace

void checkBagStructure(const std::string& path, const BagCheckLimits& limits) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the bag");
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  const Source file{&in, nullptr};
  if (size < kMagicLen || file.read(0, kMagicLen) != kMagic)
    throw InputError(path + ": byte 0: expected '#ROSBAG V2.0' (a ROS 1 bag, format 2.0)");
  Reader{path, size, limits}.records(file, kMagicLen, std::size_t(size), true);
}

}  // namespace gf::ros_interop
