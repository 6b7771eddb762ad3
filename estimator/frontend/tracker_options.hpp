// Options of the visual front-end (KLT feature tracker). Defaults follow the Ground-Fusion /
// VINS-Mono configuration (150 features, 30 px spacing, flow-back 0.5 px, F-RANSAC 1 px).
#pragma once

namespace gf {

class StrictMap;

struct TrackerOptions {
  int max_features = 150;         // target number of tracked features per frame
  int min_distance_px = 30;       // min spacing of features (Shi-Tomasi + mask circles), px
  double quality = 0.01;          // Shi-Tomasi quality level (fraction of the best corner score)
  int klt_window = 21;            // KLT window side, px (odd)
  int klt_levels = 3;             // KLT pyramid maxLevel as in cv::calcOpticalFlowPyrLK
                                  // (3 = original + 3 coarser levels)
  bool flow_back = true;          // track back cur->prev and keep only consistent tracks
  double flow_back_max_px = 0.5;  // max back-tracking error, px
  bool ransac = true;             // fundamental-matrix RANSAC on tracked features
  double ransac_px = 1.0;         // RANSAC threshold, px at the virtual focal length
  double ransac_focal_px = 460.0; // virtual focal of the RANSAC image (as VINS' FOCAL_LENGTH), px
  double ransac_confidence = 0.99;// RANSAC confidence
  bool equalize = false;          // CLAHE histogram equalisation (clip 3.0, 8x8 tiles)
  double depth_min_m = 0.3;       // valid depth range for association, m
  double depth_max_m = 6.0;
  int border_px = 1;              // features closer than this to the image edge are dropped, px
};

/// Read the options from a strict YAML map (keys = member names, all optional, range-checked;
/// throws InputError naming file:line:key). Does not call m.finish(): the caller does.
void loadTrackerOptions(StrictMap& m, TrackerOptions& o);

}  // namespace gf
