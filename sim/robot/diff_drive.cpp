#include "sim/robot/diff_drive.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gf::sim {
namespace {

int requireId(const mjModel* m, int type, const char* name, const char* what) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) {
    throw std::runtime_error(std::string("sim: robot model has no ") + what + " named '" + name +
                             "'");
  }
  return id;
}

Pose poseFrom(const mjtNum* pos, const mjtNum* mat9) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = mat9[3 * r + c];
  return Pose(Eigen::Quaterniond(R), Eigen::Vector3d(pos[0], pos[1], pos[2]));
}

// Velocity of an object in world orientation: {angular, linear}.
void objectVelocity(const mjModel* m, const mjData* d, int type, int id, Eigen::Vector3d& w,
                    Eigen::Vector3d& v) {
  mjtNum res[6];
  mj_objectVelocity(m, d, type, id, res, 0);
  w = Eigen::Vector3d(res[0], res[1], res[2]);
  v = Eigen::Vector3d(res[3], res[4], res[5]);
}

}  // namespace

DiffDriveRobot::DiffDriveRobot(const mjModel* m, const RobotNames& n) {
  base_ = requireId(m, mjOBJ_BODY, n.base, "body");
  const int jnt = m->body_jntadr[base_];
  if (jnt < 0 || m->jnt_type[jnt] != mjJNT_FREE) {
    throw std::runtime_error(std::string("sim: robot body '") + n.base + "' needs a free joint");
  }
  free_qadr_ = m->jnt_qposadr[jnt];
  free_dadr_ = m->jnt_dofadr[jnt];
  const int jl = requireId(m, mjOBJ_JOINT, n.wheel_left, "joint");
  const int jr = requireId(m, mjOBJ_JOINT, n.wheel_right, "joint");
  qadr_left_ = m->jnt_qposadr[jl];
  qadr_right_ = m->jnt_qposadr[jr];
  dadr_left_ = m->jnt_dofadr[jl];
  dadr_right_ = m->jnt_dofadr[jr];
  act_left_ = requireId(m, mjOBJ_ACTUATOR, n.wheel_left, "actuator");
  act_right_ = requireId(m, mjOBJ_ACTUATOR, n.wheel_right, "actuator");
  imu_ = requireId(m, mjOBJ_SITE, n.imu_site, "site");
  gnss_ = requireId(m, mjOBJ_SITE, n.gnss_site, "site");
  cam_ = requireId(m, mjOBJ_CAMERA, n.camera, "camera");
  const int gl = requireId(m, mjOBJ_GEOM, n.wheel_left, "geom");
  const int gr = requireId(m, mjOBJ_GEOM, n.wheel_right, "geom");
  radius_ = 0.5 * (m->geom_size[3 * gl] + m->geom_size[3 * gr]);
  // Wheel bodies are children of the base: their body_pos is the offset in b.
  const int bl = m->jnt_bodyid[jl], br = m->jnt_bodyid[jr];
  track_ = std::abs(m->body_pos[3 * bl + 1] - m->body_pos[3 * br + 1]);
  if (m->body_parentid[bl] != base_ || m->body_parentid[br] != base_ || track_ <= 0) {
    throw std::runtime_error("sim: wheel bodies must be children of the base, left of right");
  }
}

void DiffDriveRobot::place(const mjModel* m, mjData* d, double x, double y, double yaw) const {
  mjtNum* q = d->qpos + free_qadr_;
  q[0] = x;
  q[1] = y;
  q[2] = m->qpos0[free_qadr_ + 2];  // reference height: wheels touching the floor
  q[3] = std::cos(0.5 * yaw);
  q[4] = 0;
  q[5] = 0;
  q[6] = std::sin(0.5 * yaw);
  for (int i = 0; i < 6; ++i) d->qvel[free_dadr_ + i] = 0;
  mj_forward(m, d);
}

void DiffDriveRobot::command(const mjModel* m, mjData* d, double v, double omega) const {
  double wl = (v - 0.5 * omega * track_) / radius_;
  double wr = (v + 0.5 * omega * track_) / radius_;
  // Scale both targets down together so the path curvature is kept.
  double scale = 1.0;
  const int acts[2] = {act_left_, act_right_};
  const double w[2] = {wl, wr};
  for (int k = 0; k < 2; ++k) {
    const double lo = m->actuator_ctrlrange[2 * acts[k]];
    const double hi = m->actuator_ctrlrange[2 * acts[k] + 1];
    if (!m->actuator_ctrllimited[acts[k]]) continue;
    if (w[k] > hi && w[k] > 0) scale = std::min(scale, hi / w[k]);
    if (w[k] < lo && w[k] < 0) scale = std::min(scale, lo / w[k]);
  }
  d->ctrl[act_left_] = wl * scale;
  d->ctrl[act_right_] = wr * scale;
}

Pose DiffDriveRobot::T_w_b(const mjData* d) const {
  return poseFrom(d->xpos + 3 * base_, d->xmat + 9 * base_);
}

Eigen::Vector3d DiffDriveRobot::v_w(const mjModel* m, const mjData* d) const {
  Eigen::Vector3d w, v;
  objectVelocity(m, d, mjOBJ_XBODY, base_, w, v);
  return v;
}

Eigen::Vector3d DiffDriveRobot::omega_b(const mjModel* m, const mjData* d) const {
  Eigen::Vector3d w, v;
  objectVelocity(m, d, mjOBJ_XBODY, base_, w, v);
  return T_w_b(d).q.conjugate() * w;
}

Pose DiffDriveRobot::T_w_imu(const mjData* d) const {
  return poseFrom(d->site_xpos + 3 * imu_, d->site_xmat + 9 * imu_);
}

Eigen::Vector3d DiffDriveRobot::imuVelocityWorld(const mjModel* m, const mjData* d) const {
  Eigen::Vector3d w, v;
  objectVelocity(m, d, mjOBJ_SITE, imu_, w, v);
  return v;
}

Eigen::Vector3d DiffDriveRobot::imuOmegaWorld(const mjModel* m, const mjData* d) const {
  Eigen::Vector3d w, v;
  objectVelocity(m, d, mjOBJ_SITE, imu_, w, v);
  return w;
}

Pose DiffDriveRobot::T_b_imu(const mjData* d) const { return T_w_b(d).inverse() * T_w_imu(d); }

Pose DiffDriveRobot::T_b_gnss(const mjData* d) const {
  return T_w_b(d).inverse() * poseFrom(d->site_xpos + 3 * gnss_, d->site_xmat + 9 * gnss_);
}

Pose DiffDriveRobot::T_b_cam_optical(const mjData* d) const {
  const Pose T_w_cam = poseFrom(d->cam_xpos + 3 * cam_, d->cam_xmat + 9 * cam_);
  // Optical frame = MuJoCo camera frame rotated 180 deg about its x axis.
  const Pose flip(Eigen::Quaterniond(0, 1, 0, 0), Eigen::Vector3d::Zero());
  return T_w_b(d).inverse() * T_w_cam * flip;
}

}  // namespace gf::sim
