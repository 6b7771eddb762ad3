// The one owner of the estimator state: a window of frames, each owning its Ceres parameter
// blocks (pose T_w_i, speed-bias) and the preintegrated IMU / wheel measurements from the
// previous window frame to it. Frames are heap-allocated (std::unique_ptr), so the block
// addresses stay valid while the window slides: Ceres and the marginalization prior hold raw
// pointers into them, nothing is copied back and forth.
#pragma once

#include <deque>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimator/backend/feature_manager.hpp"
#include "estimator/factors/pose_manifold.hpp"
#include "estimator/preintegration/imu_preintegration.hpp"
#include "estimator/preintegration/wheel_preintegration.hpp"
#include "estimator/types/measurements.hpp"
#include "estimator/types/pose.hpp"

namespace gf {

struct Frame {
  FrameId id = 0;                  // unique, increasing
  TimeNs t_ns = 0;                 // image time
  double pose[kPoseSize] = {0, 0, 0, 0, 0, 0, 1};  // T_w_i: p (m), q (x y z w)
  double sb[kSpeedBiasSize] = {0, 0, 0, 0, 0, 0, 0, 0, 0};  // v_w (m/s), ba (m/s^2), bg (rad/s)
  bool keyframe = false;           // decided when the next frame arrives
  int n_features = 0;              // observations in this frame
  // Corner-case monitors (estimator/monitors), decided when the frame enters the window:
  bool zero_velocity = false;      // ZUPT: the robot stands still at this frame (v = 0 factor)
  bool still_interval = false;     // still since the previous window frame (relative pose = I)
  bool wheel_dropped = false;      // this interval's wheel factor dropped (anomaly / wheels
                                   // spinning while IMU + vision say still); `wheel` is null
  // Measurements from the previous window frame to this one (null for the oldest frame).
  std::shared_ptr<ImuPreintegration> imu;      // shared with the IMU factors
  std::shared_ptr<WheelPreintegration> wheel;  // null without wheel data / use_wheel false
  std::vector<ImuSample> imu_raw;      // IMU samples of that interval, both ends interpolated
  std::vector<WheelSample> wheel_raw;  // wheel samples of that interval (first = held value)

  Pose T_w_i() const {
    return Pose(Eigen::Quaterniond(pose[6], pose[3], pose[4], pose[5]),
                Eigen::Vector3d(pose[0], pose[1], pose[2]));
  }
  void setPose(const Pose& T) {
    const Eigen::Quaterniond q = T.q.normalized();
    pose[0] = T.p.x(); pose[1] = T.p.y(); pose[2] = T.p.z();
    pose[3] = q.x(); pose[4] = q.y(); pose[5] = q.z(); pose[6] = q.w();
  }
  Eigen::Map<Eigen::Vector3d> v() { return Eigen::Map<Eigen::Vector3d>(sb); }
  Eigen::Map<Eigen::Vector3d> ba() { return Eigen::Map<Eigen::Vector3d>(sb + 3); }
  Eigen::Map<Eigen::Vector3d> bg() { return Eigen::Map<Eigen::Vector3d>(sb + 6); }
  Eigen::Vector3d v() const { return Eigen::Vector3d(sb[0], sb[1], sb[2]); }
  Eigen::Vector3d ba() const { return Eigen::Vector3d(sb[3], sb[4], sb[5]); }
  Eigen::Vector3d bg() const { return Eigen::Vector3d(sb[6], sb[7], sb[8]); }
};

class Window {
 public:
  std::size_t size() const { return frames_.size(); }
  bool empty() const { return frames_.empty(); }
  Frame& operator[](std::size_t i) { return *frames_[i]; }
  const Frame& operator[](std::size_t i) const { return *frames_[i]; }
  Frame& back() { return *frames_.back(); }
  const Frame& back() const { return *frames_.back(); }
  Frame& front() { return *frames_.front(); }
  void push(std::unique_ptr<Frame> f) { frames_.push_back(std::move(f)); }
  /// Remove and return the frame at index i (pointers to other frames stay valid).
  std::unique_ptr<Frame> take(std::size_t i) {
    std::unique_ptr<Frame> f = std::move(frames_[i]);
    frames_.erase(frames_.begin() + static_cast<std::ptrdiff_t>(i));
    return f;
  }
  void clear() { frames_.clear(); }
  /// Camera poses T_w_c = T_w_i * T_i_c of every frame, by id.
  CameraPoses cameraPoses(const Pose& T_i_c) const {
    CameraPoses out;
    for (const auto& f : frames_) out[f->id] = f->T_w_i() * T_i_c;
    return out;
  }
  /// Index of the frame with this id, or -1.
  int indexOf(FrameId id) const {
    for (std::size_t i = 0; i < frames_.size(); ++i)
      if (frames_[i]->id == id) return static_cast<int>(i);
    return -1;
  }

 private:
  std::deque<std::unique_ptr<Frame>> frames_;
};

}  // namespace gf
