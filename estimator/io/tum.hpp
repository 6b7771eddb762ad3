// TUM RGB-D trajectory files: one pose per line, "t tx ty tz qx qy qz qw" (t in s, position in
// m, Hamilton quaternion x y z w of R_w_b), '#' comment lines and blank lines allowed. The same
// layout evo and the TUM/OpenVINS tools read.
#pragma once

#include <string>
#include <vector>

#include "estimator/types/pose.hpp"

namespace gf {

/// One pose of a trajectory: T = T_w_b at time t.
struct StampedPose {
  double t = 0.0;  // s
  Pose T;          // T_w_b
};

/// How a reader treats the time order of real files (TUM RGB-D's own ground truth has a
/// duplicated stamp with two different poses).
enum class TumOrder {
  Lenient,  // rows out of time order are sorted (stable); of rows with the same stamp the first
            // in the file is kept, as evo's association does (it takes the first best match);
            // each case is a warning naming file:line
  Strict,   // a stamp not strictly after the previous row's is an error (file:line)
};

/// Read a TUM file. Throws InputError naming "file:line" and what was expected for: a missing
/// file, a line without exactly 8 numbers, a non-number, NaN/inf, a quaternion whose norm is off
/// by more than 1e-3 (smaller deviations are normalised), a file holding no pose, and under
/// TumOrder::Strict a stamp that is not strictly after the previous one. '#' starts a comment
/// anywhere (a line of its own or the rest of a line); blank lines and any run of spaces, tabs
/// or a trailing '\r' are whitespace. `warnings` receives the lenient policy's messages; when
/// null they go to stderr ("warning: file:line: ...").
std::vector<StampedPose> readTum(const std::string& path, TumOrder order = TumOrder::Lenient,
                                 std::vector<std::string>* warnings = nullptr);

/// Write a TUM file atomically (complete or absent): t with 9 decimals, every other number in
/// the shortest form that reads back bit-identical. Throws std::runtime_error on I/O failure or
/// on a non-finite value.
void writeTum(const std::string& path, const std::vector<StampedPose>& poses);

}  // namespace gf
