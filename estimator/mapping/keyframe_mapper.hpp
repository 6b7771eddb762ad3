// Runs the dense map alongside the estimator: buffers the images until the estimator decides
// which frames are keyframes, fuses each keyframe with its optimized camera pose, moves the
// keyframes the window re-optimizes, and freezes those that left the window (final poses).
//
//   KeyframeMapper mapper(opt, calib.cam);
//   for each measurement m:  estimator.feed(m);
//                            if (frame) mapper.addImage(frame);
//                            mapper.sync(estimator.windowFrames());
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <vector>

#include "estimator/backend/estimator.hpp"
#include "estimator/mapping/dense_map.hpp"

namespace gf {

class KeyframeMapper {
 public:
  /// Called once per fused keyframe with its image (e.g. to fuse a reference map as well).
  using FuseHook = std::function<void(TimeNs t_ns, const RgbdFrame& frame)>;

  KeyframeMapper(const MapOptions& o, const CameraIntrinsics& cam);

  /// Buffers a copy of a camera frame (until its keyframe status is known).
  void addImage(const RgbdFrame& f);
  /// Follows the estimator's window (oldest first, Estimator::windowFrames()): fuses new
  /// keyframes, re-poses live ones, freezes keyframes that left, drops images of frames that
  /// will never be keyframes. Returns the number of keyframes fused now.
  std::size_t sync(const std::vector<Estimator::WindowFrame>& window);
  void setFuseHook(FuseHook hook) { hook_ = std::move(hook); }

  DenseMap& map() { return map_; }
  const DenseMap& map() const { return map_; }
  /// Wall time of each sync() that fused a keyframe (fusion + carving + re-posing, without
  /// the fuse hook), ms.
  const std::vector<double>& fuseMs() const { return fuse_ms_; }
  /// Camera pose each fused keyframe had when it was frozen or (live) now, by time.
  const std::map<TimeNs, Pose>& keyframePoses() const { return poses_; }
  std::size_t bufferedImages() const { return images_.size(); }

 private:
  static constexpr std::size_t kMaxBuffered = 32;  // images, > the window size

  DenseMap map_;
  std::map<TimeNs, RgbdFrame> images_;  // not yet decided
  std::map<TimeNs, Pose> poses_;        // fused keyframes
  std::vector<double> fuse_ms_;
  FuseHook hook_;
};

}  // namespace gf
