#include "scenarios/run/validity.hpp"

#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "estimator/io/strict_yaml.hpp"
#include "sim/faults/fault_params.hpp"
#include "sim/world/physics_audit.hpp"

namespace gf {
namespace {

std::string xy(const Eigen::Vector2d& p) { return fmt::format("({:.2f}, {:.2f})", p.x(), p.y()); }

/// "fault 0 (carpet_pull, 8-21 s)"
std::string faultLabel(const sim::FaultEffect& e) {
  return fmt::format("fault {} ({}, {:g}-{:g} s)", e.fault_index, e.type, e.start_s, e.end_s);
}

// Why a physical fault may have done nothing, in the terms a scenario author can change.
std::string hint(const sim::FaultEffect& e, const sim::SimConfig& cfg) {
  const sim::FaultSpec& f = cfg.faults[e.fault_index];
  if (e.type == "carpet_pull") {
    const Eigen::Vector2d c(sim::faultParam(f, "x", cfg.start.x), sim::faultParam(f, "y", cfg.start.y));
    const double d = (e.robot_xy_start - c).cwiseAbs().maxCoeff();
    if (d > 0.9)  // the carpet is a 2 m x 2 m square (sim/faults/fault_models.cpp)
      return fmt::format("the robot is not on the carpet: carpet at {} (2 m x 2 m), robot at {} at {:g} s",
                         xy(c), xy(e.robot_xy_start), e.start_s);
    return fmt::format("carpet at {}, robot at {} at {:g} s: the pull did not carry it", xy(c),
                       xy(e.robot_xy_start), e.start_s);
  }
  if (e.type == "suspension") return "the wheels did not turn while lifted: command motion inside the window";
  if (e.type == "wheel_slip")
    return "the wheels never slipped: low friction shows only when the robot accelerates, brakes or "
           "turns inside the window (or lower `friction`)";
  return "the force did not move the robot across its wheels: raise `force_n` or drive inside the window";
}

}  // namespace

RunValidity judgeRun(const sim::PhysicsAudit& audit, const sim::SimConfig& cfg) {
  RunValidity v;
  v.measured = true;
  for (const sim::FaultEffect& e : audit.effects) {
    v.effects.push_back(fmt::format("{}: body {:.3f} m/s, wheels {:.3f} m/s, wheel symptom in {} of {} 10-ms samples",
                                    faultLabel(e), e.body_speed_mean, e.wheel_speed_mean, e.symptom_samples,
                                    e.samples));
    if (e.samples == 0)
      v.problems.push_back(faultLabel(e) + " lies outside the run");
    else if (!e.effective())
      v.problems.push_back(fmt::format(
          "{} had no physical effect: body {:.3f} m/s, wheels {:.3f} m/s, no wheel slipped, skidded or spun in the "
          "air; {}",
          faultLabel(e), e.body_speed_mean, e.wheel_speed_mean, hint(e, cfg)));
  }
  for (const sim::UnplannedContact& c : audit.contacts)
    v.problems.push_back(fmt::format(
        "unplanned contact: robot geom '{}' touched '{}' from {:.2f} s to {:.2f} s at ({:.2f}, {:.2f}, {:.2f}), "
        "robot at {}",
        c.robot_geom, c.other_geom, c.start_s, c.end_s, c.p_w.x(), c.p_w.y(), c.p_w.z(), xy(c.robot_xy)));
  for (const sim::StuckSpan& s : audit.stuck)
    v.problems.push_back(fmt::format(
        "stuck: commanded {:.2f} m/s, the body moved < {:g} m/s from {:.2f} s to {:.2f} s, robot at {}", s.cmd_mps, sim::AuditOptions{}.stuck_speed_mps,
        s.start_s, s.end_s, xy(s.robot_xy)));
  return v;
}

RunValidity readValidity(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not JSON (" + e.what() + ")");
  }
  RunValidity v;
  const auto strings = [&](const char* key) {
    if (!j.contains(key) || !j[key].is_array()) throw InputError(path + ": field '" + key + "': expected an array");
    std::vector<std::string> out;
    for (const auto& s : j[key]) {
      if (!s.is_string()) throw InputError(path + ": field '" + key + "': expected strings");
      out.push_back(s.get<std::string>());
    }
    return out;
  };
  if (!j.is_object() || !j.contains("measured") || !j["measured"].is_boolean())
    throw InputError(path + ": field 'measured': expected true or false");
  v.measured = j["measured"].get<bool>();
  v.problems = strings("problems");
  v.effects = strings("fault_effects");
  return v;
}

nlohmann::json toJson(const RunValidity& v) {
  return {{"measured", v.measured}, {"valid", v.measured ? nlohmann::json(v.valid()) : nlohmann::json()},
          {"problems", v.problems}, {"fault_effects", v.effects}};
}

}  // namespace gf
