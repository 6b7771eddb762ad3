#include "estimator/mapping/keyframe_mapper.hpp"

#include <chrono>
#include <set>

namespace gf {

KeyframeMapper::KeyframeMapper(const MapOptions& o, const CameraIntrinsics& cam) : map_(o, cam) {}

void KeyframeMapper::addImage(const RgbdFrame& f) {
  RgbdFrame copy;
  copy.t_ns = f.t_ns;
  copy.rgb = f.rgb.clone();  // the producer may reuse its buffers
  copy.depth = f.depth.clone();
  images_[f.t_ns] = std::move(copy);
  // Bounded while the estimator is not initialized (its window is not shown then).
  while (images_.size() > kMaxBuffered) images_.erase(images_.begin());
}

std::size_t KeyframeMapper::sync(const std::vector<Estimator::WindowFrame>& window) {
  const auto t0 = std::chrono::steady_clock::now();
  std::set<TimeNs> in_window;
  std::size_t fused = 0;
  double hook_ms = 0;
  for (const auto& w : window) {
    in_window.insert(w.t_ns);
    const auto id = static_cast<std::uint64_t>(w.t_ns);
    if (map_.isLive(id)) {
      map_.updatePose(id, w.T_w_c);
      poses_[w.t_ns] = w.T_w_c;
      continue;
    }
    auto img = images_.find(w.t_ns);
    if (!w.keyframe || img == images_.end() || poses_.count(w.t_ns)) continue;
    map_.fuseKeyframe(id, img->second, w.T_w_c);
    poses_[w.t_ns] = w.T_w_c;
    if (hook_) {  // not part of the map's own update time
      const auto h0 = std::chrono::steady_clock::now();
      hook_(w.t_ns, img->second);
      hook_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - h0).count();
    }
    images_.erase(img);
    ++fused;
  }
  // Keyframes that left the window (or a reset emptied it) have their final pose.
  for (std::uint64_t id : map_.liveIds())
    if (!in_window.count(static_cast<TimeNs>(id))) map_.freeze(id);
  // Images up to the newest processed frame are decided unless still in the window undecided.
  const TimeNs newest = window.empty() ? -1 : window.back().t_ns;
  for (auto it = images_.begin(); it != images_.end() && it->first <= newest;) {
    const bool keep = in_window.count(it->first) && it->first == newest;
    it = keep ? std::next(it) : images_.erase(it);
  }
  if (fused > 0)
    fuse_ms_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() - hook_ms);
  return fused;
}

}  // namespace gf
