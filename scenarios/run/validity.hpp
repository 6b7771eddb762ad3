// Whether the world did what the scenario declares: a physical fault must have had a physical
// effect, and the robot must not have run into anything or stood stuck while commanded to
// drive (sim/world/physics_audit.hpp). An invalid run is not graded as a pass or a fail of the
// estimator: `run` exits 2 and says what went wrong and where.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/sim_config.hpp"
#include "sim/world/physics_audit_types.hpp"

namespace gf {

struct RunValidity {
  bool measured = false;              // false: no live simulator (a recorded dataset)
  std::vector<std::string> problems;  // one sentence each; empty = valid
  std::vector<std::string> effects;   // one line per physical fault: what it did
  bool valid() const { return problems.empty(); }
};

/// Judges a live run's physics audit against the scenario's simulator configuration.
RunValidity judgeRun(const sim::PhysicsAudit& audit, const sim::SimConfig& cfg);

/// {"measured", "valid", "problems": [...], "fault_effects": [...]} (results.json "validity",
/// and validity.json of a recorded dataset).
nlohmann::json toJson(const RunValidity& v);
/// Reads a dataset's validity.json; throws InputError naming the file and the field.
RunValidity readValidity(const std::string& path);

}  // namespace gf
