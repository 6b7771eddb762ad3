#include "scenarios/run/map_eval_truth.hpp"

#include <algorithm>
#include <cmath>

#include <mujoco/mujoco.h>

#include "sim/faults/people.hpp"
#include "sim/world/mj_handles.hpp"
#include "sim/world/scene_loader.hpp"

namespace gf {

std::optional<Pose> truthAt(const std::vector<StampedPose>& truth, double t) {
  const auto it = std::lower_bound(truth.begin(), truth.end(), t,
                                   [](const StampedPose& p, double x) { return p.t < x; });
  if (it == truth.end()) return std::nullopt;
  if (it->t == t || it == truth.begin()) {
    if (std::fabs(it->t - t) > 0.05) return std::nullopt;
    return it->T;
  }
  const auto prev = std::prev(it);
  if (it->t - prev->t > 0.05) return std::nullopt;
  return interpolate(prev->T, it->T, (t - prev->t) / (it->t - prev->t));
}

struct TruthScene::Impl {
  sim::ModelPtr model;
  sim::DataPtr data;
  std::unique_ptr<sim::PeopleMover> people;
  mjtByte groups[mjNGROUP] = {1, 1, 1, 0, 0, 0};  // what the renderer draws
};

TruthScene::TruthScene(const sim::SimConfig& cfg) : impl_(std::make_unique<Impl>()) {
  impl_->model = sim::loadScene(cfg.world_path, cfg.robot_path);
  impl_->data.reset(mj_makeData(impl_->model.get()));
  const mjModel* m = impl_->model.get();
  mjData* d = impl_->data.get();
  // The robot (free joints) goes 100 m below the floor: the camera must not see its own body
  // from other poses. People are parked (PeopleMover::park_depth_m below the floor).
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_type[j] == mjJNT_FREE) d->qpos[m->jnt_qposadr[j] + 2] = -100.0;
  impl_->people = std::make_unique<sim::PeopleMover>(m);
  if (!impl_->people->empty()) impl_->people->apply(d, 0.0, false);
  mj_kinematics(m, d);
}

TruthScene::~TruthScene() = default;

void TruthScene::castView(const Pose& T_w_c, const CameraIntrinsics& cam, int stride, double u0, double v0,
                          double z_min, double z_max, std::vector<SurfacePoint>& out) const {
  const int cols = static_cast<int>((cam.width - 1 - u0) / stride) + 1;
  const int rows = static_cast<int>((cam.height - 1 - v0) / stride) + 1;
  std::vector<Eigen::Vector3d> pts(static_cast<std::size_t>(cols) * rows);
  std::vector<int> geom(pts.size(), -1);
  const Eigen::Matrix3d R = T_w_c.R();
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      const Eigen::Vector3d ray_c((u0 + i * stride - cam.cx) / cam.fx, (v0 + j * stride - cam.cy) / cam.fy, 1.0);
      const Eigen::Vector3d vec = R * ray_c;  // z_c = 1: the ray parameter is the optical depth
      int g = -1;
      const double z = mj_ray(impl_->model.get(), impl_->data.get(), T_w_c.p.data(), vec.data(),
                              impl_->groups, 1, -1, &g);
      if (z < z_min || z > z_max || g < 0) continue;
      pts[j * cols + i] = T_w_c.p + z * vec;
      geom[j * cols + i] = g;
    }
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      const int k = j * cols + i;
      if (geom[k] < 0) continue;
      SurfacePoint s;
      s.p = pts[k];
      const int kr = i + 1 < cols ? k + 1 : k - 1, kd = j + 1 < rows ? k + cols : k - cols;
      if (kr >= 0 && kd >= 0 && geom[kr] == geom[k] && geom[kd] == geom[k]) {
        const Eigen::Vector3d n = (pts[kr] - pts[k]).cross(pts[kd] - pts[k]);
        if (n.norm() > 1e-12) {
          s.n = n.normalized();
          s.has_normal = true;
        }
      }
      out.push_back(s);
    }
}

std::vector<Eigen::Vector2d> TruthScene::peoplePath(double t_end_s, double dt_s) const {
  std::vector<Eigen::Vector2d> out;
  if (impl_->people->empty()) return out;
  const mjModel* m = impl_->model.get();
  sim::DataPtr d(mj_makeData(m));
  const std::vector<int> bodies = impl_->people->bodyIds();
  for (double t = 0; t <= t_end_s; t += dt_s) {
    impl_->people->apply(d.get(), t, true);
    for (int b : bodies) {
      const int mocap = m->body_mocapid[b];
      if (mocap >= 0) out.emplace_back(d->mocap_pos[3 * mocap], d->mocap_pos[3 * mocap + 1]);
    }
  }
  return out;
}

}  // namespace gf
