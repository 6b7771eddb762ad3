#include "estimator/mapping/map_options.hpp"

#include <stdexcept>

#include "estimator/io/strict_yaml.hpp"

namespace gf {

MapOptions loadMapOptions(const YAML::Node& node, const std::string& file, const std::string& path) {
  MapOptions o;
  if (!node || node.IsNull()) return o;
  StrictMap m(node, file, path);
  m.get("enabled", o.enabled);
  m.getInRange("voxel_size_m", o.voxel_size_m, 0.002, 1.0);
  m.getInRange("depth_min_m", o.depth_min_m, 0.0, 100.0);
  m.getInRange("depth_max_m", o.depth_max_m, 0.01, 100.0);
  m.getInRange("pixel_stride", o.pixel_stride, 1, 64);
  m.getInRange("edge_max_jump", o.edge_max_jump, 0.0, 10.0);
  m.getInRange("min_observations", o.min_observations, 1, 1000);
  m.getInRange("carve_margin_m", o.carve_margin_m, 0.0, 10.0);
  m.getInRange("carve_depth_ratio", o.carve_depth_ratio, 0.0, 1.0);
  m.getInRange("carve_stride", o.carve_stride, 1, 64);
  m.get("carve_no_return", o.carve_no_return);
  m.getInRange("max_miss_ratio", o.max_miss_ratio, 0.0, 1000.0);
  m.getInRange("max_miss_run", o.max_miss_run, 1, 255);
  m.getInRange("free_cell_m", o.free_cell_m, 0.0, 10.0);
  m.getInRange("transient_span_s", o.transient_span_s, 0.0, 1e6);
  m.getInRange("transient_misses", o.transient_misses, 1, 1000);
  m.getInRange("prune_every", o.prune_every, 0, 100000);
  m.getInRange("repose_m", o.repose_m, 0.0, 10.0);
  m.getInRange("repose_rad", o.repose_rad, 0.0, 10.0);
  int max_voxels = static_cast<int>(o.max_voxels);
  m.getInRange("max_voxels", max_voxels, 1, 2000000000);
  o.max_voxels = static_cast<std::size_t>(max_voxels);
  m.finish();
  if (o.depth_max_m <= o.depth_min_m)
    m.fail(node, "key '" + m.keyPath("depth_max_m") + "': expected more than depth_min_m");
  return o;
}

void validate(const MapOptions& o) {
  if (!(o.voxel_size_m > 0)) throw std::invalid_argument("MapOptions: voxel_size_m must be > 0");
  if (!(o.depth_max_m > o.depth_min_m))
    throw std::invalid_argument("MapOptions: depth_max_m must exceed depth_min_m");
  if (o.pixel_stride < 1 || o.carve_stride < 1)
    throw std::invalid_argument("MapOptions: pixel_stride and carve_stride must be >= 1");
  if (o.min_observations < 1) throw std::invalid_argument("MapOptions: min_observations must be >= 1");
}

}  // namespace gf
