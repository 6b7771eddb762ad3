#include "scenarios/run/event_log.hpp"

#include <utility>

namespace gf {

const std::set<std::string>& EventLog::perFrameTypes() {
  static const std::set<std::string> types{"solver", "features", "keyframe", "motion", "marginalize"};
  return types;
}

EventLog::EventLog(const std::string& path, const std::vector<std::string>& graded) : out_(path) {
  for (const auto& g : graded)
    for (const char* suffix : {"", "_start", "_end"})
      if (perFrameTypes().count(g + suffix)) keep_anyway_.insert(g + suffix);
}

void EventLog::add(Event e) {
  out_.stream() << e.toJson().dump() << "\n";
  ++count_;
  if (perFrameTypes().count(e.type) && !keep_anyway_.count(e.type)) return;
  kept_.push_back(std::move(e));
}

}  // namespace gf
