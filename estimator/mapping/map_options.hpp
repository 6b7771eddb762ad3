// Options of the dense colour map (estimator/mapping). Loaded strictly from a YAML map (the
// scenario's `map:` section, or any file): every key is a member name below.
#pragma once

#include <cstddef>
#include <string>

#include <yaml-cpp/yaml.h>

namespace gf {

struct MapOptions {
  bool enabled = false;          // build the map at all (off by default: CI time budget)
  double voxel_size_m = 0.03;    // voxel edge, m (one averaged point per voxel)
  // Depth filters, applied per pixel before fusion.
  double depth_min_m = 0.3;      // nearest depth used, m
  double depth_max_m = 4.0;      // farthest depth used, m (noise grows with z^2)
  int pixel_stride = 2;          // use every n-th pixel in u and v
  double edge_max_jump = 0.04;   // drop a pixel when a 4-neighbour (at the stride) differs in
                                 // depth by more than this fraction of its depth; 0 = off
  // Outlier removal.
  int min_observations = 3;      // keyframes that must see a voxel before it is exported
                                 // (3: hall1 ghosts 0.7 % vs 2.2 % at 2, completeness -1 %)
  double carve_margin_m = 0.08;  // free space: a voxel is seen through when the measured depth
  double carve_depth_ratio = 0.03;  // lies > margin + ratio * z behind it (z: voxel depth, m)
  int carve_stride = 4;          // pixel cell of the min-pooled carving depth image
  bool carve_no_return = true;   // depth 0 means "nothing up to the camera's depth_max_m" (the
                                 // sim and most drivers zero out-of-range depth): rays into
                                 // open space carve too (min-pooling keeps edges safe)
  double max_miss_ratio = 1.0;   // export only voxels with misses <= ratio * hits
  int max_miss_run = 3;          // ... and seen through by fewer keyframes in a row since
                                 // their last hit (people who walked away)
  double free_cell_m = 0.12;     // free-space memory cell (free_space_grid.hpp), m; 0 = off:
                                 // a voxel new in space seen empty before starts with those
                                 // views as misses (docs/mapping.md)
  double transient_span_s = 0.5;  // a voxel hit only within this span (s) and seen through
  int transient_misses = 1;       // at least this often is transient (a passing person:
                                  // body depth / walking speed ~0.2 s); 0 s = off
  int prune_every = 10;          // keyframes between deleting carved-away voxels (0 = never)
  // Window re-optimization: a keyframe whose pose moved more than this is re-fused.
  double repose_m = 0.002;       // m
  double repose_rad = 0.002;     // rad
  std::size_t max_voxels = 4000000;  // memory cap: new voxels beyond it are dropped
};

/// Reads a map options node (null = defaults). Unknown keys, wrong types or out-of-range values
/// throw InputError naming `file`, the line and the key (`path` is the key prefix, e.g. "map").
MapOptions loadMapOptions(const YAML::Node& node, const std::string& file,
                          const std::string& path = "map");

/// Throws std::invalid_argument when an option is out of range.
void validate(const MapOptions& o);

}  // namespace gf
