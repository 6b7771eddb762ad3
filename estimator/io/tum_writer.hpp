// A TUM trajectory written pose by pose (long runs: nothing kept in memory), published
// atomically by commit(). Same bytes as writeTum() (estimator/io/tum.hpp) for the same poses.
#pragma once

#include <string>

#include "estimator/io/atomic_stream.hpp"
#include "estimator/io/tum.hpp"

namespace gf {

class TumWriter {
 public:
  /// Opens "<path>.tmp" and writes the header line. Throws std::runtime_error on I/O failure.
  explicit TumWriter(const std::string& path);
  /// One line; throws std::runtime_error on a non-finite value.
  void add(const StampedPose& p);
  /// Renames into place (see AtomicOfstream::commit).
  void commit() { out_.commit(); }
  std::size_t size() const { return n_; }

 private:
  AtomicOfstream out_;
  std::size_t n_ = 0;
};

}  // namespace gf
