#include "sim/world/warning_monitor.hpp"

#include <stdexcept>
#include <string>

namespace gf::sim {

const char* WarningMonitor::name(int warning) {
  switch (warning) {
    case mjWARN_INERTIA: return "INERTIA (near-singular inertia matrix)";
    case mjWARN_CONTACTFULL: return "CONTACTFULL (too many contacts)";
    case mjWARN_CNSTRFULL: return "CNSTRFULL (too many constraints)";
    case mjWARN_VGEOMFULL: return "VGEOMFULL (too many visual geoms)";
    case mjWARN_BADQPOS: return "BADQPOS (bad number in qpos; MuJoCo reset the state)";
    case mjWARN_BADQVEL: return "BADQVEL (bad number in qvel; MuJoCo reset the state)";
    case mjWARN_BADQACC: return "BADQACC (bad number in qacc; MuJoCo reset the state)";
    case mjWARN_BADCTRL: return "BADCTRL (bad number in ctrl)";
    default: return "UNKNOWN";
  }
}

void WarningMonitor::reset(const mjData* d) {
  for (int i = 0; i < mjNWARNING; ++i) seen_[i] = d->warning[i].number;
}

void WarningMonitor::check(const mjData* d, double t_s) {
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number != seen_[i]) {
      seen_[i] = d->warning[i].number;
      throw std::runtime_error("sim: MuJoCo warning " + std::string(name(i)) + " at t=" +
                               std::to_string(t_s) + " s (info " +
                               std::to_string(d->warning[i].lastinfo) + ")");
    }
  }
}

}  // namespace gf::sim
