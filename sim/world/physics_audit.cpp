#include "sim/world/physics_audit.hpp"

#include <algorithm>
#include <cmath>

#include "sim/dataset/truth_labels.hpp"
#include "sim/faults/fault_params.hpp"

namespace gf::sim {
namespace {

std::string geomName(const mjModel* m, int g) {
  const char* n = mj_id2name(m, mjOBJ_GEOM, g);
  if (n && *n) return n;
  const char* b = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
  return "geom #" + std::to_string(g) + (b && *b ? std::string(" of body '") + b + "'" : "");
}

}  // namespace

PhysicsAuditor::PhysicsAuditor(const mjModel* m, int base_body, const std::vector<FaultSpec>& faults,
                               const AuditOptions& opt)
    : opt_(opt), base_(base_body), faults_(faults) {
  robot_geom_.assign(static_cast<std::size_t>(m->ngeom), 0);
  support_geom_.assign(static_cast<std::size_t>(m->ngeom), 0);
  for (int g = 0; g < m->ngeom; ++g) {
    int b = m->geom_bodyid[g];
    while (b > 0 && b != base_body) b = m->body_parentid[b];
    robot_geom_[g] = b == base_body;
  }
  for (const char* n : {"wheel_left", "wheel_right", "caster"}) {
    const int g = mj_name2id(m, mjOBJ_GEOM, n);
    if (g >= 0) support_geom_[g] = 1;
  }
  for (std::size_t i = 0; i < faults_.size(); ++i)
    if (isPhysicalFault(faults_[i].type))
      effects_.push_back({i, faults_[i].type, faults_[i].start_s, faults_[i].end_s});
}

bool PhysicsAuditor::insideFault(double t_s) const {
  return std::any_of(faults_.begin(), faults_.end(),
                     [&](const FaultSpec& f) { return t_s >= f.start_s && t_s < f.end_s; });
}

void PhysicsAuditor::step(const mjModel* m, const mjData* d, double t_s, double cmd_v_mps) {
  const mjtNum* p = d->xpos + 3 * base_;
  const Eigen::Vector2d xy(p[0], p[1]);
  contacts(m, d, t_s, xy);
  mjtNum vel[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, base_, vel, 0);  // [angular; linear], world
  stuck(t_s, cmd_v_mps, std::hypot(vel[3], vel[4]), xy);
}

// A robot geom touching a non-robot geom is unplanned unless it is a wheel or the caster (spheres)
// touched near its bottom: the floor, a slope, a bump it climbs, a rug or the fault carpet.
void PhysicsAuditor::contacts(const mjModel* m, const mjData* d, double t_s, const Eigen::Vector2d& xy) {
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.exclude != 0) continue;
    const bool r1 = robot_geom_[c.geom1], r2 = robot_geom_[c.geom2];
    if (r1 == r2) continue;  // robot-robot, or two world geoms
    const int rg = r1 ? c.geom1 : c.geom2, og = r1 ? c.geom2 : c.geom1;
    if (support_geom_[rg]) {
      const double bottom = d->geom_xpos[3 * rg + 2] - m->geom_size[3 * rg];
      if (c.pos[2] - bottom <= opt_.step_height_m) continue;
    }
    auto it = std::find_if(open_.begin(), open_.end(),
                           [&](const Open& o) { return o.robot == rg && o.other == og; });
    if (it != open_.end()) {
      it->last_s = t_s;
      continue;
    }
    Open o;
    o.c = {geomName(m, rg), geomName(m, og), t_s, t_s, Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]), xy};
    o.robot = rg, o.other = og, o.last_s = t_s;
    open_.push_back(o);
  }
  for (auto it = open_.begin(); it != open_.end();) {
    if (t_s - it->last_s <= opt_.contact_gap_s) {
      ++it;
      continue;
    }
    it->c.end_s = it->last_s;
    closed_.push_back(it->c);
    it = open_.erase(it);
  }
}

void PhysicsAuditor::stuck(double t_s, double cmd_v_mps, double speed_mps, const Eigen::Vector2d& xy) {
  const bool still = std::abs(cmd_v_mps) > opt_.stuck_cmd_mps && speed_mps < opt_.stuck_speed_mps &&
                     !insideFault(t_s);
  if (still && !stuck_open_) {
    stuck_open_ = true;
    stuck_cur_ = {t_s, t_s, std::abs(cmd_v_mps), xy};
  } else if (still) {
    stuck_cur_.end_s = t_s;
    stuck_cur_.cmd_mps = std::max(stuck_cur_.cmd_mps, std::abs(cmd_v_mps));
  } else if (stuck_open_) {
    stuck_open_ = false;
    if (stuck_cur_.end_s - stuck_cur_.start_s > opt_.stuck_min_s) stuck_.push_back(stuck_cur_);
  }
}

void PhysicsAuditor::wheel(const WheelTruthSample& w, double body_speed_mps, const Eigen::Vector2d& xy) {
  const double t = toSec(w.t_ns);
  for (FaultEffect& e : effects_) {
    if (t < e.start_s || t >= e.end_s) continue;
    if (e.samples == 0) e.robot_xy_start = xy;
    const double n = e.samples;
    e.body_speed_mean = (e.body_speed_mean * n + body_speed_mps) / (n + 1);
    const double wheel = 0.5 * (std::abs(w.rim_mps[0]) + std::abs(w.rim_mps[1]));
    e.wheel_speed_mean = (e.wheel_speed_mean * n + wheel) / (n + 1);
    ++e.samples;
    if (wheelSlipped(w, opt_.slip_mps)) ++e.symptom_samples;
  }
}

PhysicsAudit PhysicsAuditor::audit() const {
  PhysicsAudit a;
  a.contacts = closed_;
  for (const Open& o : open_) {
    a.contacts.push_back(o.c);
    a.contacts.back().end_s = o.last_s;
  }
  std::sort(a.contacts.begin(), a.contacts.end(),
            [](const UnplannedContact& x, const UnplannedContact& y) { return x.start_s < y.start_s; });
  a.stuck = stuck_;
  if (stuck_open_ && stuck_cur_.end_s - stuck_cur_.start_s > opt_.stuck_min_s) a.stuck.push_back(stuck_cur_);
  a.effects = effects_;
  return a;
}

}  // namespace gf::sim
