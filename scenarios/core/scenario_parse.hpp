// Section parsers of the scenario file (internal to the loader).
#pragma once

#include "estimator/io/strict_yaml.hpp"
#include "scenarios/core/scenario.hpp"

namespace gf::detail {

void parseRobot(StrictMap m, sim::StartPose& out);
void parseRoute(StrictMap m, sim::RouteConfig& out, double duration_s);
void parseSensors(StrictMap m, sim::SimConfig& out);
void parseGnss(StrictMap m, sim::GnssSimConfig& out);  // scenario_gnss.cpp
void parseFaults(const YAML::Node& list, const std::string& file, double duration_s,
                 std::vector<sim::FaultSpec>& out);
void parseChecks(StrictMap m, Checks& out);

}  // namespace gf::detail
