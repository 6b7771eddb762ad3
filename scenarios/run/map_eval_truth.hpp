// The sim's true geometry for the dense-map evaluation: the scenario's MuJoCo world loaded once
// more (no renderer), walking people parked under the floor and the robot moved out of the way,
// so mj_ray sees only the static scene. Reference surface samples are ray-cast from the true
// camera poses; the people's walking paths give the volume where ghosts would be.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "estimator/io/tum.hpp"
#include "estimator/types/calibration.hpp"
#include "estimator/types/pose.hpp"
#include "sim/sim_config.hpp"

namespace gf {

/// A sample of the true static surface (world frame, m); normal from neighbouring rays on
/// the same geom (has_normal false at geom borders).
struct SurfacePoint {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  bool has_normal = false;
};

/// Body truth at time t (s), interpolated; none when t lies outside or in a gap > 50 ms.
std::optional<Pose> truthAt(const std::vector<StampedPose>& truth, double t);

class TruthScene {
 public:
  /// Throws std::runtime_error when the world cannot be loaded.
  explicit TruthScene(const sim::SimConfig& cfg);
  ~TruthScene();

  /// Ray-casts the static scene from camera pose T_w_c (optical frame, pinhole intrinsics) on
  /// a pixel grid of `stride` px starting at (u0, v0); keeps hits with optical depth in
  /// [z_min, z_max] m, appended to `out`.
  void castView(const Pose& T_w_c, const CameraIntrinsics& cam, int stride, double u0, double v0,
                double z_min, double z_max, std::vector<SurfacePoint>& out) const;

  /// Horizontal positions (x, y, m) of every walker sampled every dt_s over [0, t_end_s]
  /// (walking, as if always visible); empty for worlds without people.
  std::vector<Eigen::Vector2d> peoplePath(double t_end_s, double dt_s) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gf
