// An output file written incrementally but published atomically: the stream writes to
// "<path>.tmp"; commit() flushes and renames it into place. Destroyed without commit() (an
// exception, an interrupted run), it removes the temporary file, so the path holds either the
// old file or nothing new — never a half-written one. (One-shot writes: atomic_file.hpp.)
#pragma once

#include <fstream>
#include <string>

namespace gf {

class AtomicOfstream {
 public:
  /// Opens "<path>.tmp" (truncated). Throws std::runtime_error when it cannot be opened.
  explicit AtomicOfstream(std::string path);
  ~AtomicOfstream();
  AtomicOfstream(const AtomicOfstream&) = delete;
  AtomicOfstream& operator=(const AtomicOfstream&) = delete;

  /// The temporary file's stream (valid until commit()).
  std::ostream& stream() { return out_; }
  /// Flushes, closes and renames into place. Throws std::runtime_error on a write or rename
  /// failure (the temporary file is removed). A second call does nothing.
  void commit();
  bool committed() const { return committed_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace gf
