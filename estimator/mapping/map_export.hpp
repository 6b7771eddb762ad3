// Map files: binary little-endian PLY point clouds (x y z float, red green blue uchar; opens in
// MeshLab, CloudCompare, Open3D) and a 2-D occupancy slice as PGM for navigation.
#pragma once

#include <string>
#include <vector>

#include "estimator/mapping/voxel_map.hpp"

namespace gf {

/// Writes points as binary_little_endian PLY, atomically (complete or absent). Throws
/// std::runtime_error on I/O failure.
void writePly(const std::string& path, const std::vector<MapPoint>& points);
/// Reads a PLY written by writePly (binary_little_endian, vertex x y z float + red green blue
/// uchar, in that order). Throws std::runtime_error on any other layout or a short file.
std::vector<MapPoint> readPly(const std::string& path);

struct OccupancySliceOptions {
  double cell_m = 0.05;       // grid cell, m
  double floor_z_max = 0.05;  // points below this height (m, map z) are floor: free
  double obstacle_z_min = 0.10, obstacle_z_max = 1.5;  // height band of obstacles, m
};

/// A top-down occupancy grid from the points, written as binary PGM (P5, ROS map_server
/// colours: 0 occupied, 254 free, 205 unknown; row 0 = largest y). The header comment states
/// the resolution and the world position of the lower-left cell corner. Atomic.
void writeOccupancyPgm(const std::string& path, const std::vector<MapPoint>& points,
                       const OccupancySliceOptions& o = {});

}  // namespace gf
