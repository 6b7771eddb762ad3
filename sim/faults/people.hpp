// Walking people: every mocap body named "gf_person_<k>" of the world that has a custom numeric
// "gf_person_<k>_path" = {cx, cy, rx, ry, period_s, phase_rad} walks a closed ellipse
//   p(t) = (cx + rx cos th, cy + ry sin th, 0),  th = 2 pi t / period + phase   (m, world)
// facing its direction of travel (body x forward, z up). A deterministic function of the
// scenario time, set every physics step before the step (no state, no randomness). People are
// visual only (their geoms do not collide): they walk through the robot, never push it.
#pragma once

#include <vector>

#include <mujoco/mujoco.h>
#include <opencv2/core.hpp>

namespace gf::sim {

class PeopleMover {
 public:
  /// Finds the walkers of the model; throws std::runtime_error on a malformed path.
  explicit PeopleMover(const mjModel* m);

  bool empty() const { return walkers_.empty(); }
  int count() const { return static_cast<int>(walkers_.size()); }
  /// Body ids of the walkers (segmentation images name bodies).
  std::vector<int> bodyIds() const;

  /// Sets every walker's mocap pose for scenario time t_s; hidden walkers are parked
  /// `park_depth_m` below the floor (out of every view).
  void apply(mjData* d, double t_s, bool visible = true) const;
  /// "Pixel belongs to a moving object": CV_8UC1, 255 where the segmentation image (body id
  /// per pixel, Renderer::render) shows a walker and `moving` is true, 0 elsewhere.
  cv::Mat movingMask(const cv::Mat& segment_id32s, bool moving) const;
  static constexpr double park_depth_m = 10.0;

 private:
  struct Walker {
    int body = -1, mocap = -1;
    double cx = 0, cy = 0, rx = 0, ry = 0;  // m
    double period_s = 1, phase_rad = 0;
  };
  std::vector<Walker> walkers_;
};

}  // namespace gf::sim
