#include "estimator/io/atomic_stream.hpp"

#include <cstdio>
#include <stdexcept>
#include <utility>

namespace gf {

AtomicOfstream::AtomicOfstream(std::string path)
    : path_(std::move(path)), tmp_(path_ + ".tmp"), out_(tmp_, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error(path_ + ": cannot open for writing");
}

AtomicOfstream::~AtomicOfstream() {
  if (committed_) return;
  out_.close();
  std::remove(tmp_.c_str());
}

void AtomicOfstream::commit() {
  if (committed_) return;
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || out_.fail()) {
    std::remove(tmp_.c_str());
    throw std::runtime_error(path_ + ": write failed");
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    throw std::runtime_error(path_ + ": cannot rename temporary file into place");
  }
  committed_ = true;
}

}  // namespace gf
