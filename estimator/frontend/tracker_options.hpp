// Options of the visual front-end (KLT feature tracker). Defaults follow the Ground-Fusion /
// VINS-Mono configuration (150 features, 30 px spacing, flow-back 0.5 px, F-RANSAC 1 px).
#pragma once

namespace gf {

class StrictMap;

struct TrackerOptions {
  int max_features = 150;         // target number of tracked features per frame
  int min_distance_px = 30;       // min spacing of features (Shi-Tomasi + mask circles), px
  double quality = 0.01;          // Shi-Tomasi quality level (fraction of the best corner score)
  // Absolute floor on the Shi-Tomasi score (cv::cornerMinEigenVal, blockSize 3, Sobel 3, 8-bit
  // image); 0: none (default). The quality level is relative to the best corner of the area
  // still free, so on a textureless view it admits image-noise corners. Measured scores of the
  // detected corners (first 8 s): wall2 640x480 median 7e-5 (noise), office3 8.5e-3 (10th
  // percentile 1.8e-3), hall1 5.7e-3 (7e-4), corridor1 2.7e-3 (3.5e-4), but motionblur3
  // 320x240 median 9.5e-5: blurred real corners score like noise. A floor of 3e-4 fixed wall2
  // full (visual init on noise corners, ATE 1.82 m -> wheel_dynamic, 0.38 m) and starved
  // motionblur3 (99 -> 1 tracked feature per frame, ATE 0.019 -> 3.0 m): off by default.
  double min_eigen = 0.0;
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
