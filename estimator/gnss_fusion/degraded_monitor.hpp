// GNSS availability for the gnss_degraded / gnss_recovered events (#8).
//
// "Available" satellites pass every screen that judges the signal itself (elevation mask,
// reported std, C/N0, residual test) and may still be in the tracked-epochs warm-up of a fresh
// lock (PreparedEpoch::acquiring). Degraded = fewer than `min_sats` available for longer than
// `after_s`: no standalone position fix. The satellites that remain are still fused (tight
// coupling helps with 1-3 of them). Recovered = an epoch with >= min_sats available again; they
// enter the factors once their warm-up ends (the gnss_epoch events' n_used). The same rule
// covers the start (satellites being acquired are not an outage) and a run that starts without
// sky (degraded after_s after the first check).
#pragma once

#include <optional>

#include "estimator/types/measurements.hpp"

namespace gf::gnss_fusion {

struct DegradedTransition {
  bool degraded = false;  // the new state
  double since_s = 0;     // time since the last epoch with >= min_sats available (or the start), s
  int available = 0;      // of the newest epoch
  int usable = 0;         // of the newest epoch: in the factors (warm-up passed)
};

class DegradedMonitor {
 public:
  DegradedMonitor(int min_sats, double after_s) : min_sats_(min_sats), after_s_(after_s) {}
  /// One GNSS epoch at t_ns (ns): satellites available (PreparedEpoch::acquiring) and usable.
  void addEpoch(TimeNs t_ns, int available, int usable);
  /// Called at each solve with the newest frame time (ns): the state change, if any.
  std::optional<DegradedTransition> check(TimeNs t_ns);
  bool degraded() const { return degraded_; }

 private:
  int min_sats_;
  double after_s_;
  bool degraded_ = false;
  TimeNs first_check_t_ = -1;  // first check() (start of the grace period)
  TimeNs last_ok_t_ = -1;      // newest epoch with >= min_sats available
  int last_available_ = 0, last_usable_ = 0;
};

}  // namespace gf::gnss_fusion
