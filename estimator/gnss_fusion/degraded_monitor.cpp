#include "estimator/gnss_fusion/degraded_monitor.hpp"

#include <algorithm>

namespace gf::gnss_fusion {

void DegradedMonitor::addEpoch(TimeNs t_ns, int available, int usable) {
  last_available_ = available;
  last_usable_ = usable;
  if (available >= min_sats_) last_ok_t_ = std::max(last_ok_t_, t_ns);
}

std::optional<DegradedTransition> DegradedMonitor::check(TimeNs t_ns) {
  if (first_check_t_ < 0) first_check_t_ = t_ns;
  const TimeNs ref = last_ok_t_ >= 0 ? last_ok_t_ : first_check_t_;
  const double since = toSec(t_ns - ref);
  const bool deg = since > after_s_;
  if (deg == degraded_) return std::nullopt;
  degraded_ = deg;
  return DegradedTransition{deg, since, last_available_, last_usable_};
}

}  // namespace gf::gnss_fusion
