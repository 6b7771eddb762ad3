#include "estimator/gnss_fusion/sat_screening.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "estimator/gnss/sat_position.hpp"
#include "estimator/gnss/spp_model.hpp"

namespace gf::gnss_fusion {

const char* rejectName(Reject r) {
  switch (r) {
    case Reject::None: return "none";
    case Reject::NoEphemeris: return "no_ephemeris";
    case Reject::Elevation: return "elevation";
    case Reject::Std: return "std";
    case Reject::Track: return "track_count";
    case Reject::Cn0: return "cn0";
    case Reject::Residual: return "residual";
  }
  return "?";
}

const char* systemLetter(GnssSystem s) {
  switch (s) {
    case GnssSystem::GPS: return "G";
    case GnssSystem::Galileo: return "E";
    case GnssSystem::BeiDou: return "C";
    case GnssSystem::GLONASS: return "R";
    case GnssSystem::QZSS: return "J";
  }
  return "?";
}

int clockGroup(GnssSystem s) {
  switch (s) {
    case GnssSystem::GPS:
    case GnssSystem::QZSS: return 0;
    case GnssSystem::Galileo: return 1;
    case GnssSystem::BeiDou: return 2;
    case GnssSystem::GLONASS: return 3;
  }
  return 0;
}

int PreparedEpoch::usable() const {
  return static_cast<int>(std::count_if(sats.begin(), sats.end(), [](const SatMeas& s) { return s.usable(); }));
}

int PreparedEpoch::acquiring() const {
  return static_cast<int>(std::count_if(sats.begin(), sats.end(), [](const SatMeas& s) {
    return s.reject == Reject::None || s.reject == Reject::Track;
  }));
}

namespace {

Reject screen(const GnssObservation& o, double el_rad, const GnssFusionOptions& opt) {
  if (opt.use_elevation_mask && el_rad < opt.elevation_mask_deg * M_PI / 180.0) return Reject::Elevation;
  if (opt.use_std_check && (o.pr_std_m > opt.max_pr_std_m || o.dopp_std_hz > opt.max_dopp_std_hz))
    return Reject::Std;
  if (opt.use_track_check && o.lock_count < opt.min_track_count) return Reject::Track;
  if (opt.use_cn0_check && o.cn0_dbhz < opt.min_cn0_dbhz) return Reject::Cn0;
  return Reject::None;
}

SatMeas modelOne(const GnssObservation& o, const GnssEpoch& e, const gnss::NavData& nav,
                 const Eigen::Vector3d& rx, const GnssFusionOptions& opt) {
  SatMeas s;
  s.sys = o.sys;
  s.prn = o.prn;
  s.pr_m = o.pseudorange_m;
  gnss::detail::SppCandidate c;
  c.obs = &o;
  c.tx = gnss::satelliteAtTransmit(nav, o.sys, o.prn, e.gps_time_s, o.pseudorange_m);
  if (!c.tx.ok || o.sys == GnssSystem::GLONASS || o.pseudorange_m <= 0) {
    s.reject = Reject::NoEphemeris;
    return s;
  }
  gnss::SppOptions so;
  so.elevation_mask_deg = -90.0;  // the mask is ours (screen), with its own switch
  const gnss::detail::SppRow row = gnss::detail::modelPseudorange(c, rx, nav, so);
  s.sat_pos = row.sat_pos;
  s.sat_vel = row.sat_vel;
  s.los = row.los;
  s.corr_m = row.predicted_m - row.range_m;
  s.sat_drift_mps = gnss::kSpeedOfLight * c.tx.state.clock_drift_sps;
  s.el_rad = row.azel.el_rad;
  s.az_rad = row.azel.az_rad;
  const double sin_el = std::max(std::sin(s.el_rad), 0.1);
  s.sigma_pr_m = std::sqrt(o.pr_std_m * o.pr_std_m + std::pow(opt.pr_sigma_m / sin_el, 2));
  const double lambda = gnss::kSpeedOfLight / o.frequency_hz;
  s.has_doppler = o.doppler_hz != 0.0;
  s.rr_mps = -lambda * o.doppler_hz;
  s.sigma_rr_mps = std::sqrt(std::pow(o.dopp_std_hz * lambda, 2) + std::pow(opt.dopp_sigma_mps / sin_el, 2));
  s.reject = screen(o, s.el_rad, opt);
  return s;
}

}  // namespace

PreparedEpoch prepareEpoch(const GnssEpoch& e, const gnss::NavData& nav, const Eigen::Vector3d& rx_ecef,
                           const GnssFusionOptions& o) {
  PreparedEpoch p;
  p.t_ns = e.t_ns;
  p.gps_time_s = e.gps_time_s;
  for (const auto& obs : e.obs) p.sats.push_back(modelOne(obs, e, nav, rx_ecef, o));
  return p;
}

double modelRange(const SatMeas& s, const Eigen::Vector3d& rx_ecef) {
  return (s.sat_pos - rx_ecef).norm() + s.corr_m;
}

double medianOf(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

int residualTest(PreparedEpoch& p, const Eigen::Vector3d& rx_ecef,
                 const std::map<int, double>* clock_pred, const GnssFusionOptions& o) {
  std::map<int, std::vector<double>> by_group;
  for (auto& s : p.sats) {
    if (!s.usable()) continue;
    s.residual_m = s.pr_m - modelRange(s, rx_ecef);
    by_group[clockGroup(s.sys)].push_back(s.residual_m);
  }
  std::map<int, double> clock;
  for (auto& [g, v] : by_group) {
    if (v.size() >= 3) {
      clock[g] = medianOf(std::move(v));
    } else if (clock_pred && clock_pred->count(g)) {
      clock[g] = clock_pred->at(g);
    }
  }
  int rejected = 0;
  for (auto& s : p.sats) {
    if (!s.usable() || !clock.count(clockGroup(s.sys))) continue;
    const double d = std::abs(s.residual_m - clock.at(clockGroup(s.sys)));
    if (d > std::max(o.residual_max_m, o.residual_sigmas * s.sigma_pr_m)) {
      s.reject = Reject::Residual;
      ++rejected;
    }
  }
  return rejected;
}

int innovationTest(PreparedEpoch& p, const Eigen::Vector3d& rx_ecef, const std::map<int, double>& clock_pred,
                   double gate_sigmas, double pred_sigma_m) {
  std::map<int, std::vector<SatMeas*>> by_group;
  for (auto& s : p.sats) {
    if (!s.usable() || !clock_pred.count(clockGroup(s.sys))) continue;
    s.residual_m = s.pr_m - modelRange(s, rx_ecef);
    by_group[clockGroup(s.sys)].push_back(&s);
  }
  auto outlier = [&](const SatMeas& s, double clock) {
    return std::abs(s.residual_m - clock) > gate_sigmas * std::hypot(s.sigma_pr_m, pred_sigma_m);
  };
  int rejected = 0;
  for (auto& [g, sats] : by_group) {
    double clock = clock_pred.at(g);
    const auto n_out = std::count_if(sats.begin(), sats.end(), [&](const SatMeas* s) { return outlier(*s, clock); });
    if (sats.size() >= 4 && 2 * static_cast<std::size_t>(n_out) > sats.size()) {
      std::vector<double> r;
      r.reserve(sats.size());
      for (const SatMeas* s : sats) r.push_back(s->residual_m);
      clock = medianOf(std::move(r));
    }
    for (SatMeas* s : sats)
      if (outlier(*s, clock)) {
        s->reject = Reject::Residual;
        ++rejected;
      }
  }
  return rejected;
}

}  // namespace gf::gnss_fusion
