#include "sim/robot/wheel_truth.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gf::sim {
namespace {

int need(const mjModel* m, int type, const char* name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw std::runtime_error(std::string("sim: wheel truth needs '") + name + "'");
  return id;
}

}  // namespace

WheelContactProbe::WheelContactProbe(const mjModel* m, int base_body, double radius_m)
    : base_(base_body), radius_(radius_m) {
  const char* names[2] = {"wheel_left", "wheel_right"};
  for (int k = 0; k < 2; ++k) {
    body_[k] = need(m, mjOBJ_BODY, names[k]);
    geom_[k] = need(m, mjOBJ_GEOM, names[k]);
    dof_[k] = m->jnt_dofadr[need(m, mjOBJ_JOINT, names[k])];
  }
}

WheelTruthSample WheelContactProbe::sample(const mjModel* m, const mjData* d, TimeNs t) const {
  WheelTruthSample s;
  s.t_ns = t;
  // Heading: the base x axis projected on the horizontal plane.
  const mjtNum* R = d->xmat + 9 * base_;
  double hx = R[0], hy = R[3];
  const double n = std::hypot(hx, hy);
  if (n > 1e-9) hx /= n, hy /= n;
  for (int k = 0; k < 2; ++k) {
    s.rim_mps[k] = d->qvel[dof_[k]] * radius_;
    mjtNum vel[6];
    mj_objectVelocity(m, d, mjOBJ_BODY, body_[k], vel, 0);  // [angular; linear], world
    s.ground_mps[k] = vel[3] * hx + vel[4] * hy;
    s.lateral_mps[k] = -vel[3] * hy + vel[4] * hx;
  }
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    for (int k = 0; k < 2; ++k)
      if (con.geom1 == geom_[k] || con.geom2 == geom_[k]) s.contact[k] = true;
  }
  return s;
}

}  // namespace gf::sim
