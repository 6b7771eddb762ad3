// Synthetic RGB-D frames for the mapping tests: an analytic scene (floor z = 0, wall x = 3,
// optional box) ray-cast at 160x120 from a known camera pose, with seeded depth noise.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include <opencv2/core.hpp>

#include "estimator/types/calibration.hpp"
#include "estimator/types/measurements.hpp"
#include "estimator/types/pose.hpp"

namespace gf::test {

struct Box {
  Eigen::Vector3d lo, hi;  // m, world
};

struct Scene {
  double wall_x = 3.0;     // plane x = wall_x
  bool has_box = false;
  Box box{{1.5, -0.2, 0.0}, {1.9, 0.2, 1.2}};
  double noise_m = 0.0;    // depth noise std, m
};

inline CameraIntrinsics smallCamera() {
  CameraIntrinsics c;
  c.width = 160;
  c.height = 120;
  c.fx = c.fy = 100;
  c.cx = 79.5;
  c.cy = 59.5;
  return c;
}

/// Camera at position p looking along world +x rotated by yaw (rad) about z.
inline Pose lookingX(const Eigen::Vector3d& p, double yaw = 0) {
  Eigen::Matrix3d R;
  R << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // optical axes: x_c = -y_w, y_c = -z_w, z_c = x_w
  return Pose(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R), p);
}

inline double rayBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Box& b) {
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::fabs(d[k]) < 1e-12) {
      if (o[k] < b.lo[k] || o[k] > b.hi[k]) return -1;
      continue;
    }
    double a = (b.lo[k] - o[k]) / d[k], c = (b.hi[k] - o[k]) / d[k];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
  }
  return t0 <= t1 && t0 > 0 ? t0 : -1;
}

/// Ray parameter (= optical depth, the ray has z_c = 1) of the nearest surface; colour index.
inline double castRay(const Scene& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d, int* which) {
  double best = std::numeric_limits<double>::infinity();
  *which = -1;
  if (d.x() > 1e-9) { const double t = (s.wall_x - o.x()) / d.x(); if (t > 0 && t < best) { best = t; *which = 0; } }
  if (d.z() < -1e-9) { const double t = -o.z() / d.z(); if (t > 0 && t < best) { best = t; *which = 1; } }
  if (s.has_box) { const double t = rayBox(o, d, s.box); if (t > 0 && t < best) { best = t; *which = 2; } }
  return best;
}

inline RgbdFrame render(const Scene& s, const CameraIntrinsics& c, const Pose& T_w_c, std::uint64_t seed,
                        TimeNs t_ns = 0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  RgbdFrame f;
  f.t_ns = t_ns;
  f.rgb = cv::Mat(c.height, c.width, CV_8UC3, cv::Scalar(0, 0, 0));
  f.depth = cv::Mat(c.height, c.width, CV_16UC1, cv::Scalar(0));
  const cv::Vec3b colours[3] = {{200, 100, 50}, {50, 200, 100}, {10, 10, 250}};  // BGR
  for (int v = 0; v < c.height; ++v)
    for (int u = 0; u < c.width; ++u) {
      const Eigen::Vector3d ray_c((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0);
      int which = -1;
      const double z = castRay(s, T_w_c.p, T_w_c.q * ray_c, &which);
      if (which < 0 || !std::isfinite(z) || z > c.depth_max_m) continue;  // no return: 0
      const double zn = z + s.noise_m * n(rng);
      f.depth.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(std::lround(zn * 1e3));
      f.rgb.at<cv::Vec3b>(v, u) = colours[which];
    }
  return f;
}

/// Distance from a world point to the nearest scene surface (wall, floor, box faces), m.
inline double surfaceDistance(const Scene& s, const Eigen::Vector3d& p) {
  double d = std::min(std::fabs(p.x() - s.wall_x), std::fabs(p.z()));
  if (s.has_box) {
    const Eigen::Vector3d q = p.cwiseMax(s.box.lo).cwiseMin(s.box.hi);
    const Eigen::Vector3d out = p - q;
    const double inside = std::min({p.x() - s.box.lo.x(), s.box.hi.x() - p.x(), p.y() - s.box.lo.y(),
                                    s.box.hi.y() - p.y(), p.z() - s.box.lo.z(), s.box.hi.z() - p.z()});
    d = std::min(d, out.norm() > 0 ? out.norm() : inside);
  }
  return d;
}

}  // namespace gf::test
