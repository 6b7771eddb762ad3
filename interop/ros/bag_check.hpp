// Structural check of a ROS 1 bag (format 2.0) before rosbag_storage opens it. rosbag trusts the
// length fields of its records: a corrupt length makes it allocate that many bytes (a 4-byte
// length of 1.1 GB was found by fuzz/rosbag_fuzz.cpp) or read past the file. Here every record
// (op, header fields, data) of the file and of each uncompressed chunk must lie inside its
// container, a chunk's uncompressed size must be plausible, and the bag header's index position
// and counts must fit the file; otherwise gf::InputError names the bag, the byte offset and what
// was expected.
#pragma once

#include <cstdint>
#include <string>

namespace gf::ros_interop {

struct BagCheckLimits {
  std::uint64_t max_chunk_bytes = 1ull << 30;  // uncompressed chunk size limit, bytes
  std::uint32_t max_ratio = 256;               // compressed chunk: size <= ratio * stored + 64 KiB
};

/// Throws gf::InputError unless `path` is a structurally sound ROS bag 2.0.
void checkBagStructure(const std::string& path, const BagCheckLimits& limits = {});

}  // namespace gf::ros_interop
