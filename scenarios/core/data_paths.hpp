// Where the program finds assets/ and scenarios/: $GF_DATA_DIR, else the source tree it was
// built from, else the install prefix (share/groundfusion).
#pragma once

#include <string>

namespace gf {

/// Root holding assets/ and scenarios/. Throws InputError when none is found.
std::string dataRoot();
/// Absolute path of a file under assets/ (e.g. "worlds/office.xml").
std::string assetPath(const std::string& rel);

}  // namespace gf
