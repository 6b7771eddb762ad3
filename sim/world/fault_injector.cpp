#include "sim/world/fault_injector.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/faults/camera_faults.hpp"
#include "sim/faults/fault_models.hpp"
#include "sim/faults/fault_params.hpp"
#include "sim/faults/gnss_faults.hpp"

namespace gf::sim {
namespace {

int requireId(const mjModel* m, int type, const char* name, const std::string& fault) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) {
    throw std::runtime_error("sim: fault " + fault + " needs '" + name +
                             "' in the model (load the scene with faultModelXml)");
  }
  return id;
}

bool has(const std::vector<FaultSpec>& faults, const std::string& type) {
  return std::any_of(faults.begin(), faults.end(),
                     [&](const FaultSpec& f) { return f.type == type; });
}

}  // namespace

FaultInjector::FaultInjector(const std::vector<FaultSpec>& faults, std::uint64_t seed)
    : faults_(faults), sensors_(faults, seed), lights_(faults) {
  for (const FaultSpec& f : faults_) {
    validateFault(f);
    timeline_.push_back({f.type, f.start_s, f.end_s, f.params, faultTruth(f.type)});
  }
  push_ = has(faults_, "push") || has(faults_, "collision");
}

void FaultInjector::bind(const mjModel* m, int base_body) {
  base_ = base_body;
  wheel_geoms_.clear();
  nominal_friction_.clear();
  if (has(faults_, "wheel_slip")) {
    for (const char* n : {"wheel_left", "wheel_right"}) {
      const int g = requireId(m, mjOBJ_GEOM, n, "wheel_slip");
      wheel_geoms_.push_back(g);
      nominal_friction_.push_back(m->geom_friction[3 * g]);
    }
  }
  if (has(faults_, "suspension")) {
    const int b = requireId(m, mjOBJ_BODY, FaultModelNames::lift_body, "suspension");
    lift_mocap_ = m->body_mocapid[b];
    lift_weld_ = requireId(m, mjOBJ_EQUALITY, FaultModelNames::lift_weld, "suspension");
    if (lift_mocap_ < 0) throw std::runtime_error("sim: gf_lift must be a mocap body");
  }
  if (has(faults_, "carpet_pull")) {
    carpet_act_ = requireId(m, mjOBJ_ACTUATOR, FaultModelNames::carpet_actuator, "carpet_pull");
  }
  lights_.bind(m);
  bound_ = true;
}

void FaultInjector::applyPhysics(mjModel* m, mjData* d, double t_s) {
  if (faults_.empty()) return;
  if (!bound_) throw std::logic_error("FaultInjector::applyPhysics before bind");
  if (!wheel_geoms_.empty()) applySlip(m, t_s);
  if (lift_weld_ >= 0) applySuspension(m, d, t_s);
  if (carpet_act_ >= 0) applyCarpet(d, t_s);
  if (push_) applyPush(d, t_s);
  if (!lights_.empty()) lights_.apply(m, t_s);
}

// Sum of the active pushes as a world-frame force on the base's centre of mass.
void FaultInjector::applyPush(mjData* d, double t_s) const {
  double fx = 0, fy = 0;
  for (const FaultSpec& f : faults_) {
    if ((f.type != "push" && f.type != "collision") || !active(f, t_s)) continue;
    const double n = faultParam(f, "force_n", 200), dir = faultParam(f, "dir_deg", 90) * M_PI / 180;
    fx += n * std::cos(dir);
    fy += n * std::sin(dir);
  }
  mjtNum* x = d->xfrc_applied + 6 * base_;
  x[0] = fx;
  x[1] = fy;
  x[2] = 0;
}

// Lowest friction of the active slip windows, nominal otherwise.
void FaultInjector::applySlip(mjModel* m, double t_s) {
  for (std::size_t k = 0; k < wheel_geoms_.size(); ++k) {
    double mu = nominal_friction_[k];
    for (const FaultSpec& f : faults_) {
      if (f.type == "wheel_slip" && active(f, t_s)) mu = std::min(mu, faultParam(f, "friction", 0.05));
    }
    m->geom_friction[3 * wheel_geoms_[k]] = mu;
  }
}

// At the window start the mocap target is put at the base pose (last kinematics) + lift.
void FaultInjector::applySuspension(mjModel* m, mjData* d, double t_s) {
  const FaultSpec* on = nullptr;
  for (const FaultSpec& f : faults_) {
    if (f.type == "suspension" && active(f, t_s)) on = &f;
  }
  if (on && !lifted_) {
    mjtNum* p = d->mocap_pos + 3 * lift_mocap_;
    mjtNum* q = d->mocap_quat + 4 * lift_mocap_;
    for (int i = 0; i < 3; ++i) p[i] = d->xpos[3 * base_ + i];
    p[2] += faultParam(*on, "lift_m", 0.03);
    for (int i = 0; i < 4; ++i) q[i] = d->xquat[4 * base_ + i];
  }
  lifted_ = on != nullptr;
  m->eq_active[lift_weld_] = lifted_ ? 1 : 0;
}

// Sum of the active pulls, each ramped up after its start and down before its end.
void FaultInjector::applyCarpet(mjData* d, double t_s) {
  double v = 0;
  for (const FaultSpec& f : faults_) {
    if (f.type != "carpet_pull" || !active(f, t_s)) continue;
    const double ramp = faultParam(f, "ramp_s", 0.5);
    const double s = std::min({1.0, (t_s - f.start_s) / ramp, (f.end_s - t_s) / ramp});
    v += faultParam(f, "speed", 0.3) * std::max(0.0, s);
  }
  d->ctrl[carpet_act_] = v;
}

// GNSS faults edit or drop receiver epochs; other measurements pass unchanged.
void FaultInjector::applySensors(std::vector<Measurement>& batch) {
  if (faults_.empty()) return;
  sensors_.apply(batch);
  batch.erase(std::remove_if(batch.begin(), batch.end(),
                             [&](Measurement& x) {
                               auto* e = std::get_if<GnssEpoch>(&x);
                               return e && !applyGnssFaults(faults_, *e);
                             }),
              batch.end());
}

double FaultInjector::exposureGain(double t_s, double nominal) const {
  double g = nominal;
  for (const FaultSpec& f : faults_) {
    if (f.type == "darkness" && active(f, t_s)) g *= faultParam(f, "gain", 0.03);
  }
  return g;
}

double FaultInjector::blurExposure(double t_s, int& subframes) const {
  double e = 0;
  subframes = 0;
  for (const FaultSpec& f : faults_) {
    if (f.type != "motion_blur" || !active(f, t_s)) continue;
    e = std::max(e, faultParam(f, "exposure_s", 0.03));
    subframes = std::max(subframes, static_cast<int>(faultParam(f, "subframes", 8)));
  }
  return e;
}

bool FaultInjector::peopleVisible(double t_s) const {
  bool any = false;
  for (const FaultSpec& f : faults_) {
    if (f.type != "people") continue;
    if (active(f, t_s)) return true;
    any = true;
  }
  return !any;
}

double FaultInjector::peopleTime(double t_s) const {
  bool any = false;
  double walked = 0;
  for (const FaultSpec& f : faults_) {
    if (f.type != "dynamic_objects") continue;
    any = true;
    walked += std::max(0.0, std::min(t_s, f.end_s) - f.start_s);
  }
  return any ? walked : t_s;
}

void FaultInjector::applyImage(double t_s, cv::Mat& rgb_bgr8, cv::Mat& depth_m32f) const {
  double frac = 0;
  for (const FaultSpec& f : faults_) {
    if (f.type == "occlusion" && active(f, t_s)) frac = std::max(frac, faultParam(f, "fraction", 1.0));
  }
  if (frac > 0) occludeImage(frac, rgb_bgr8, depth_m32f);
}

}  // namespace gf::sim
