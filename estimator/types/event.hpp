// Typed events: what the estimator decided, when, and the statistic behind it. The scenario
// checker grades these against the fault timeline; it never reaches into estimator internals.
#pragma once

#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "estimator/types/measurements.hpp"

namespace gf {

struct Event {
  TimeNs t_ns = 0;          // measurement time the decision refers to (scenario clock)
  std::string type;         // e.g. "initialized", "keyframe", "solver", "reset", "stationary"
  nlohmann::json data;      // statistic behind the decision, e.g. {"mode":"visual"}

  /// One line of events.jsonl: {"t": seconds, "type": ..., ...data}.
  nlohmann::json toJson() const {
    nlohmann::json j = data.is_object() ? data : nlohmann::json::object();
    j["t"] = toSec(t_ns);
    j["type"] = type;
    return j;
  }
};

}  // namespace gf
