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

/// Strictly read a TUM file. Throws InputError naming "file:line" and what was expected for:
/// a missing file, a line without exactly 8 numbers, a non-number, NaN/inf, a quaternion whose
/// norm is off by more than 1e-3 (smaller deviations are normalised), a timestamp that is not
/// strictly after the previous one (unsorted or duplicate), and a file holding no pose.
std::vector<StampedPose> readTum(const std::string& path);

/// Write a TUM file atomically (complete or absent): t with 9 decimals, every other number in
/// the shortest form that reads back bit-identical. Throws std::runtime_error on I/O failure or
/// on a non-finite value.
void writeTum(const std::string& path, const std::vector<StampedPose>& poses);

}  // namespace gf
