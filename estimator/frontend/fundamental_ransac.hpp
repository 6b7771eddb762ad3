// Outlier rejection of feature tracks with a fundamental-matrix RANSAC, done (as in VINS-Mono)
// on undistorted points re-projected into a virtual pinhole image of focal `focal_px`, so that
// the pixel threshold means the same for every camera.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace gf {

struct FundamentalRansacOptions {
  double focal_px = 460.0;    // virtual focal length, px
  double thresh_px = 1.0;     // max distance to the epipolar line in the virtual image, px
  double confidence = 0.99;   // RANSAC confidence
};

/// Inlier flags (1 = inlier) for correspondences a[i] <-> b[i] given as undistorted normalized
/// points (x, y, 1). Fewer than 8 pairs: all are returned as inliers. Deterministic.
std::vector<unsigned char> fundamentalInliers(const std::vector<Eigen::Vector3d>& a,
                                              const std::vector<Eigen::Vector3d>& b,
                                              const FundamentalRansacOptions& opt);

}  // namespace gf
