// Visual front-end: pyramidal KLT tracking with flow-back check, fundamental-matrix RANSAC,
// Shi-Tomasi top-up with a spacing mask, depth association and normalized-plane velocities.
//
// Per frame (track()):
//   1. BGR -> gray (CV_8UC1 input is used as is), optional CLAHE.
//   2. KLT prev -> cur (optionally seeded by a gyro rotation prediction, see track()).
//   3. Flow-back: track cur -> prev (seeded mirrored to the forward seed, not at prev), keep
//      when |back - prev| <= flow_back_max_px.
//   4. F-matrix RANSAC on undistorted points re-projected with a virtual focal length.
//   5. Spacing mask: survivors sorted by age (longest first, then id), a survivor inside the
//      circle of an older one is dropped; then Shi-Tomasi fills up to max_features.
//   6. Depth and velocity for every output feature.
// Deterministic: same frames in -> same output (the RANSAC uses a fixed-seed std::mt19937_64).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "estimator/frontend/camera_model.hpp"
#include "estimator/frontend/tracker_options.hpp"
#include "estimator/types/measurements.hpp"

namespace gf {

/// One feature observed in one frame.
struct FeatureObs {
  int id = -1;        // stable id, unique over the tracker's lifetime (also across reset())
  int age = 0;        // number of frames this feature has been observed, 1 = detected now
  cv::Point2f uv;     // distorted pixel position (as in the image), px
  Eigen::Vector3d xy1 = Eigen::Vector3d(0, 0, 1);  // undistorted normalized plane, z = 1
  double depth_m = 0; // depth along the optical axis (z), m; 0 = no valid depth.
                      // Camera-frame point: p_c = xy1 * depth_m.
  Eigen::Vector2d vel = Eigen::Vector2d::Zero();  // d(xy1.xy)/dt vs previous frame, 1/s
                                                  // (0 for new features / first frame)
};

/// Result of one track() call.
struct FrameFeatures {
  TimeNs t_ns = 0;
  std::vector<FeatureObs> features;  // tracked ones first (in previous order), then new ones
  int n_tracked = 0;             // features carried over from the previous frame
  int n_new = 0;                 // features detected in this frame
  int n_lost = 0;                // KLT failures or tracks leaving the image border
  int n_rejected_flowback = 0;   // rejected by the flow-back check
  int n_rejected_ransac = 0;     // rejected by the F-matrix RANSAC
  int n_rejected_mask = 0;       // dropped as too close to an older feature
  bool used_prediction = false;  // the rotation prediction seeded KLT (not the fallback)
  double ms_detect = 0;          // wall time of mask + Shi-Tomasi, ms
  double ms_track = 0;           // wall time of gray/pyramid + KLT + flow-back + RANSAC, ms
  double mean_intensity = -1;    // mean gray level of the image as delivered (before CLAHE),
                                 // 0-255; -1 = unknown (tracks fed without an image)
};

class FeatureTracker {
 public:
  /// Throws std::invalid_argument on inconsistent options.
  FeatureTracker(const TrackerOptions& opt, const CameraModel& cam);

  /// Process one frame. f.rgb: CV_8UC3 BGR (or CV_8UC1 gray), camera size. f.depth: CV_16UC1
  /// mm registered to rgb, same size, or empty (then every depth_m = 0). Throws
  /// std::invalid_argument on a wrong type/size.
  ///
  /// R_prev_cur (optional) = R_cprev_ccur: rotation of the CURRENT camera frame expressed in
  /// the PREVIOUS camera frame, p_cprev = R_prev_cur * p_ccur (rotation part only), e.g.
  /// R_i_c^T * R_iprev_icur * R_i_c from gyro integration between the two frame times. Each
  /// previous feature's bearing b_prev = unproject(uv_prev) is predicted to the current image
  /// as project(R_prev_cur^T * b_prev) (infinite-depth / pure-rotation assumption) and
  /// used as KLT initial flow. When fewer than 10 predicted tracks succeed, KLT is rerun from
  /// the previous positions (used_prediction = false then).
  FrameFeatures track(const RgbdFrame& f, const Eigen::Matrix3d* R_prev_cur = nullptr);

  /// Forget all tracks (next frame detects from scratch). Ids keep counting up.
  void reset();

  const TrackerOptions& options() const { return opt_; }
  const CameraModel& camera() const { return cam_; }

 private:
  struct Track {  // one live feature, state as of the previous frame
    int id;
    int age;
    cv::Point2f uv;
    Eigen::Vector3d xy1;
  };

  cv::Mat toGray(const cv::Mat& rgb) const;
  void checkFrame(const RgbdFrame& f) const;
  std::vector<cv::Point2f> predict(const Eigen::Matrix3d& R_prev_cur) const;
  std::vector<unsigned char> kltForward(const std::vector<cv::Mat>& pyr,
                                        const std::vector<cv::Point2f>* guess,
                                        std::vector<cv::Point2f>& cur) const;
  void trackExisting(const std::vector<cv::Mat>& pyr, const Eigen::Matrix3d* R_prev_cur,
                     std::vector<Track>& out, FrameFeatures& res);
  void applyMaskAndDetect(const cv::Mat& gray, std::vector<Track>& tracks, FrameFeatures& res);
  void fillObservations(const RgbdFrame& f, const std::vector<Track>& tracks,
                        FrameFeatures& res) const;

  TrackerOptions opt_;
  CameraModel cam_;
  std::vector<cv::Mat> prev_pyr_;  // KLT pyramid of the previous gray image
  std::vector<Track> prev_;        // features of the previous frame
  TimeNs prev_t_ns_ = 0;
  bool has_prev_ = false;
  int next_id_ = 0;
};

}  // namespace gf
