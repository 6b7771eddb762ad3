#include "sim/faults/fault_models.hpp"

#include <cmath>
#include <sstream>

#include "sim/faults/fault_params.hpp"

namespace gf::sim {
namespace {

const FaultSpec* firstOf(const SimConfig& cfg, const std::string& type) {
  for (const FaultSpec& f : cfg.faults)
    if (f.type == type) return &f;
  return nullptr;
}

std::string suspensionXml() {
  return "<mujoco model=\"gf_fault_suspension\">\n"
         "  <worldbody>\n"
         "    <body name=\"gf_lift\" mocap=\"true\" pos=\"0 0 0.2\"/>\n"
         "  </worldbody>\n"
         "  <equality>\n"
         "    <weld name=\"gf_lift\" body1=\"gf_lift\" body2=\"base\" relpose=\"0 0 0 1 0 0 0\"\n"
         "          active=\"false\" solref=\"0.02 1\"/>\n"
         "  </equality>\n"
         "</mujoco>\n";
}

// Carpet under the robot start, slide axis = body x = pull direction.
std::string carpetXml(const SimConfig& cfg, const FaultSpec& f) {
  const double yaw = faultParam(f, "dir_deg", cfg.start.yaw_deg) * M_PI / 180.0;
  const double x = faultParam(f, "x", cfg.start.x), y = faultParam(f, "y", cfg.start.y);
  std::ostringstream o;
  o.precision(12);
  o << "<mujoco model=\"gf_fault_carpet\">\n"
    << "  <worldbody>\n"
    << "    <body name=\"gf_carpet\" pos=\"" << x << " " << y << " 0\" quat=\""
    << std::cos(yaw / 2) << " 0 0 " << std::sin(yaw / 2) << "\">\n"
    << "      <joint name=\"gf_carpet_slide\" type=\"slide\" axis=\"1 0 0\" armature=\"0.1\"/>\n"
    << "      <geom name=\"gf_carpet\" type=\"box\" size=\"1 1 0.001\" pos=\"0 0 0.002\"\n"
    << "            mass=\"3\" friction=\"1.0 0.005 0.0001\" condim=\"3\" rgba=\"0.45 0.12 0.1 1\"/>\n"
    << "    </body>\n"
    << "  </worldbody>\n"
    << "  <contact>\n"
    << "    <exclude body1=\"world\" body2=\"gf_carpet\"/>\n"
    << "  </contact>\n"
    << "  <actuator>\n"
    << "    <velocity name=\"gf_carpet_drive\" joint=\"gf_carpet_slide\" kv=\"300\"\n"
    << "              ctrlrange=\"-5 5\" forcerange=\"-400 400\"/>\n"
    << "  </actuator>\n"
    << "</mujoco>\n";
  return o.str();
}

}  // namespace

std::vector<std::string> faultModelXml(const SimConfig& cfg) {
  std::vector<std::string> out;
  if (firstOf(cfg, "suspension")) out.push_back(suspensionXml());
  if (const FaultSpec* f = firstOf(cfg, "carpet_pull")) out.push_back(carpetXml(cfg, *f));
  return out;
}

}  // namespace gf::sim
