#include "estimator/frontend/tracker_options.hpp"

#include "estimator/io/strict_yaml.hpp"

namespace gf {

void loadTrackerOptions(StrictMap& m, TrackerOptions& o) {
  m.getInRange("max_features", o.max_features, 1, 10000);
  m.getInRange("min_distance_px", o.min_distance_px, 1, 1000);
  m.getInRange("quality", o.quality, 1e-6, 1.0);
  m.getInRange("min_eigen", o.min_eigen, 0.0, 1e3);
  m.getInRange("klt_window", o.klt_window, 3, 201);
  m.getInRange("klt_levels", o.klt_levels, 0, 8);
  m.get("flow_back", o.flow_back);
  m.getInRange("flow_back_max_px", o.flow_back_max_px, 0.0, 100.0);
  m.get("ransac", o.ransac);
  m.getInRange("ransac_px", o.ransac_px, 1e-3, 100.0);
  m.getInRange("ransac_focal_px", o.ransac_focal_px, 1.0, 1e5);
  m.getInRange("ransac_confidence", o.ransac_confidence, 0.5, 0.999999);
  m.get("equalize", o.equalize);
  m.getInRange("depth_min_m", o.depth_min_m, 0.0, 1000.0);
  m.getInRange("depth_max_m", o.depth_max_m, 0.0, 1000.0);
  m.getInRange("border_px", o.border_px, 0, 1000);
  if (o.depth_max_m <= o.depth_min_m)
    m.fail(m.node(), "key '" + m.keyPath("depth_max_m") + "': must be > depth_min_m");
  if (o.klt_window % 2 == 0)
    m.fail(m.node(), "key '" + m.keyPath("klt_window") + "': must be odd");
}

}  // namespace gf
