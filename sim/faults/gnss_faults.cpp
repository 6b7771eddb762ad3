#include "sim/faults/gnss_faults.hpp"

#include <algorithm>
#include <cstddef>

#include "sim/faults/fault_params.hpp"

namespace gf::sim {
namespace {

// Strongest first: C/N0 descending, then system and PRN ascending (deterministic).
void sortStrongestFirst(std::vector<GnssObservation>& obs) {
  std::stable_sort(obs.begin(), obs.end(), [](const GnssObservation& a, const GnssObservation& b) {
    if (a.cn0_dbhz != b.cn0_dbhz) return a.cn0_dbhz > b.cn0_dbhz;
    if (a.sys != b.sys) return a.sys < b.sys;
    return a.prn < b.prn;
  });
}

void keepStrongest(GnssEpoch& e, std::size_t count) {
  sortStrongestFirst(e.obs);
  if (e.obs.size() > count) e.obs.resize(count);
}

void reflectWeakest(GnssEpoch& e, std::size_t count, double bias_m, double cn0_drop_db) {
  sortStrongestFirst(e.obs);
  const std::size_t n = std::min(count, e.obs.size());
  for (std::size_t k = e.obs.size() - n; k < e.obs.size(); ++k) {
    e.obs[k].pseudorange_m += bias_m;
    e.obs[k].cn0_dbhz -= cn0_drop_db;
  }
}

std::size_t countParam(const FaultSpec& f, double def) {
  return static_cast<std::size_t>(std::max(0.0, faultParam(f, "count", def)));
}

}  // namespace

bool applyGnssFaults(const std::vector<FaultSpec>& faults, GnssEpoch& epoch) {
  const double t = toSec(epoch.t_ns);
  for (const FaultSpec& f : faults) {
    if (t < f.start_s || t >= f.end_s) continue;
    if (f.type == "gnss_blockage") return false;
    if (f.type == "gnss_few_sats") keepStrongest(epoch, countParam(f, 4));
    if (f.type == "gnss_nlos") {
      reflectWeakest(epoch, countParam(f, 3), faultParam(f, "bias_m", 30.0),
                     faultParam(f, "cn0_drop_db", 8.0));
    }
  }
  return true;
}

}  // namespace gf::sim
