// Write a file so that it is either complete or absent: write to "<path>.tmp", then rename.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace gf {

/// Calls `write(stream)`, then renames into place. Throws std::runtime_error on I/O failure
/// (the temporary file is removed).
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace gf
