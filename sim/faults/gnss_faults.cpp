#include "sim/faults/gnss_faults.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>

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

void multipath(const FaultSpec& f, GnssEpoch& e) {
  const double delay = faultParam(f, "delay_m", 15.0), drop = faultParam(f, "cn0_drop_db", 3.0);
  const int prn = static_cast<int>(faultParam(f, "prn", 0));
  if (prn <= 0) return reflectWeakest(e, countParam(f, 2), delay, drop);
  const int sys = static_cast<int>(faultParam(f, "sys", -1));
  for (GnssObservation& o : e.obs) {
    if (o.prn != prn || (sys >= 0 && static_cast<int>(o.sys) != sys)) continue;
    o.pseudorange_m += delay;
    o.cn0_dbhz -= drop;
  }
}

// Standard normal number from a 64-bit key (a generator seeded by the key: stateless faults).
double hashNormal(std::uint64_t key) {
  std::mt19937_64 rng(key * 0x9E3779B97F4A7C15ULL + 0x632BE59BD9B4E019ULL);
  return std::normal_distribution<double>(0.0, 1.0)(rng);
}

void extraNoise(const FaultSpec& f, GnssEpoch& e) {
  const double s_pr = faultParam(f, "sigma_m", 3.0), s_d = faultParam(f, "dopp_sigma_hz", 0.0);
  for (GnssObservation& o : e.obs) {
    const std::uint64_t key = static_cast<std::uint64_t>(e.t_ns) * 131 +
                              static_cast<std::uint64_t>(o.sys) * 1000 + static_cast<std::uint64_t>(o.prn);
    o.pseudorange_m += s_pr * hashNormal(2 * key);
    if (o.doppler_hz != 0.0) o.doppler_hz += s_d * hashNormal(2 * key + 1);
  }
}

}  // namespace

bool applyGnssFaults(const std::vector<FaultSpec>& faults, GnssEpoch& epoch) {
  const double t = toSec(epoch.t_ns);
  for (const FaultSpec& f : faults) {
    if (t < f.start_s || t >= f.end_s) continue;
    if (f.type == "gnss_blockage" || f.type == "gnss_outage") return false;
    if (f.type == "gnss_few_sats" || f.type == "gnss_few_satellites") keepStrongest(epoch, countParam(f, 4));
    if (f.type == "gnss_nlos") {
      reflectWeakest(epoch, countParam(f, 3), faultParam(f, "bias_m", 30.0),
                     faultParam(f, "cn0_drop_db", 8.0));
    }
    if (f.type == "gnss_multipath") multipath(f, epoch);
    if (f.type == "gnss_noise") extraNoise(f, epoch);
  }
  return true;
}

}  // namespace gf::sim
