#include "estimator/gnss/spp.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "estimator/gnss/atmosphere.hpp"
#include "estimator/gnss/gnss_time.hpp"
#include "estimator/gnss/spp_model.hpp"

namespace gf::gnss {
namespace detail {

SppRow modelPseudorange(const SppCandidate& c, const Eigen::Vector3d& rx, const NavData& nav,
                        const SppOptions& opt) {
  SppRow r;
  const Eigen::Vector3d& ps = c.tx.state.pos_ecef_m;
  double tau = (ps - rx).norm() / kSpeedOfLight;  // signal travel time, s
  for (int i = 0; i < 2; ++i) tau = (earthRotation(ps, tau) - rx).norm() / kSpeedOfLight;
  r.sat_pos = earthRotation(ps, tau);
  r.sat_vel = earthRotation(c.tx.state.vel_ecef_mps, tau);
  r.range_m = (r.sat_pos - rx).norm();
  r.los = (r.sat_pos - rx) / r.range_m;
  double sin_el = 1.0;
  r.azel.el_rad = M_PI / 2;
  if (rx.norm() > 6.0e6) {  // corrections and the mask need a position near the Earth's surface
    r.azel = azimuthElevation(rx, r.sat_pos);
    if (r.azel.el_rad < opt.elevation_mask_deg * M_PI / 180.0) return r;
    const Geodetic g = ecefToGeodetic(rx);
    const double f_ratio = kFreqL1Hz / c.obs->frequency_hz;
    if (opt.use_iono && nav.iono_gps.valid)
      r.iono_m = kSpeedOfLight * f_ratio * f_ratio *
                 klobucharDelayS(nav.iono_gps, g.lat_rad, g.lon_rad, r.azel.az_rad, r.azel.el_rad,
                                 toWeekTow(c.tx.t_tx_gps_s).tow_s);
    if (opt.use_tropo) r.tropo_m = troposphereDelayM(g.lat_rad, g.height_m, r.azel.el_rad, opt.relative_humidity);
    sin_el = std::max(std::sin(r.azel.el_rad), 0.05);
  }
  r.predicted_m = r.range_m - kSpeedOfLight * c.tx.clock_l1_s + r.iono_m + r.tropo_m;
  const double s2 = opt.code_sigma_m * opt.code_sigma_m;
  r.var_m2 = s2 + s2 / (sin_el * sin_el) + std::pow(opt.code_bias_sigma_m, 2) +
             std::pow(opt.iono_residual_fraction * r.iono_m, 2) +
             std::pow(opt.tropo_sigma_m / (sin_el + 0.1), 2) + std::pow(c.tx.accuracy_m, 2);
  r.usable = true;
  return r;
}

}  // namespace detail

namespace {

using detail::SppCandidate;
using detail::SppRow;

GnssSystem clockSystem(GnssSystem s) { return s == GnssSystem::QZSS ? GnssSystem::GPS : s; }

std::vector<SppCandidate> gatherCandidates(const GnssEpoch& ep, const NavData& nav, const SppOptions& opt) {
  std::vector<SppCandidate> out;
  for (const auto& o : ep.obs) {
    if (std::find(opt.systems.begin(), opt.systems.end(), o.sys) == opt.systems.end()) continue;
    if (o.sys == GnssSystem::GLONASS || o.pseudorange_m <= 0.0 || o.cn0_dbhz < opt.min_cn0_dbhz) continue;
    SppCandidate c;
    c.obs = &o;
    c.tx = satelliteAtTransmit(nav, o.sys, o.prn, ep.gps_time_s, o.pseudorange_m, opt.max_ephemeris_age_s);
    if (c.tx.ok) out.push_back(c);
  }
  return out;
}

// State of the position solve: position, clocks per clock system, and the last linearisation.
struct LsqState {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  std::map<GnssSystem, double> clock_m;
  std::vector<SppRow> rows;  // per candidate at `pos`
  std::vector<bool> used;    // per candidate, in the last linearisation
  Eigen::VectorXd std_resid; // standardized residuals of the used rows (in candidate order)
  int n = 0, nx = 0;
  double chi2 = 0.0;
};

// Builds H, weighted residual at the current state; returns the clock systems (columns 3..).
std::vector<GnssSystem> linearise(const std::vector<SppCandidate>& cands, const std::vector<bool>& active,
                                  const NavData& nav, const SppOptions& opt, LsqState& s,
                                  Eigen::MatrixXd& a, Eigen::VectorXd& b) {
  std::vector<GnssSystem> groups;
  s.rows.assign(cands.size(), SppRow{});
  s.used.assign(cands.size(), false);
  for (std::size_t i = 0; i < cands.size(); ++i) {
    if (!active[i]) continue;
    s.rows[i] = detail::modelPseudorange(cands[i], s.pos, nav, opt);
    if (!s.rows[i].usable) continue;
    s.used[i] = true;
    const GnssSystem g = clockSystem(cands[i].obs->sys);
    if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  }
  s.n = static_cast<int>(std::count(s.used.begin(), s.used.end(), true));
  s.nx = 3 + static_cast<int>(groups.size());
  a.setZero(s.n, s.nx);
  b.setZero(s.n);
  int k = 0;
  for (std::size_t i = 0; i < cands.size(); ++i) {
    if (!s.used[i]) continue;
    const GnssSystem g = clockSystem(cands[i].obs->sys);
    const int col = 3 + static_cast<int>(std::find(groups.begin(), groups.end(), g) - groups.begin());
    const double w = 1.0 / std::sqrt(s.rows[i].var_m2);
    a.block<1, 3>(k, 0) = -s.rows[i].los.transpose() * w;
    a(k, col) = w;
    b(k) = (cands[i].obs->pseudorange_m - s.rows[i].predicted_m - s.clock_m[g]) * w;
    ++k;
  }
  return groups;
}

// Gauss-Newton on the active candidates. Returns "" on success, else the reason.
std::string solveLsq(const std::vector<SppCandidate>& cands, const std::vector<bool>& active,
                     const NavData& nav, const SppOptions& opt, LsqState& s) {
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  for (int it = 0; it < opt.max_iterations; ++it) {
    const std::vector<GnssSystem> groups = linearise(cands, active, nav, opt, s, a, b);
    if (s.n < s.nx) return "too few satellites";
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
    if (qr.rank() < s.nx) return "singular geometry";
    const Eigen::VectorXd dx = qr.solve(b);
    s.pos += dx.head<3>();
    for (std::size_t g = 0; g < groups.size(); ++g) s.clock_m[groups[g]] += dx(3 + g);
    if (dx.head<3>().norm() < opt.convergence_m && s.pos.norm() > 6.0e6) {
      linearise(cands, active, nav, opt, s, a, b);  // residuals at the solution
      if (s.n < s.nx) return "too few satellites";
      s.chi2 = b.squaredNorm();
      const Eigen::MatrixXd hat = a * (a.transpose() * a).ldlt().solve(a.transpose());
      s.std_resid.resize(s.n);
      for (int k = 0; k < s.n; ++k) s.std_resid(k) = b(k) / std::sqrt(std::max(1e-9, 1.0 - hat(k, k)));
      return "";
    }
  }
  return "no convergence";
}

void computeDop(const std::vector<SppRow>& rows, const std::vector<bool>& used, SppResult& r) {
  const Eigen::Matrix3d rot = enuFromEcefRotation(r.llh.lat_rad, r.llh.lon_rad);
  Eigen::MatrixXd g(std::count(used.begin(), used.end(), true), 4);
  int k = 0;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (used[i]) g.row(k++) << -(rot * rows[i].los).transpose(), 1.0;
  const Eigen::Matrix4d q = (g.transpose() * g).inverse();
  r.gdop = std::sqrt(q.trace());
  r.pdop = std::sqrt(q(0, 0) + q(1, 1) + q(2, 2));
  r.hdop = std::sqrt(q(0, 0) + q(1, 1));
  r.vdop = std::sqrt(q(2, 2));
}

void fillResult(const std::vector<SppCandidate>& cands, const std::vector<bool>& active,
                const LsqState& s, SppResult& r) {
  r.pos_ecef_m = s.pos;
  r.llh = ecefToGeodetic(s.pos);
  r.n_sats = s.n;
  r.chi2 = s.chi2;
  r.dof = s.n - s.nx;
  for (std::size_t i = 0; i < cands.size(); ++i) {
    SppSatellite sat;
    sat.sys = cands[i].obs->sys;
    sat.prn = cands[i].obs->prn;
    const SppRow& row = s.rows[i];
    sat.az_rad = row.azel.az_rad, sat.el_rad = row.azel.el_rad;
    sat.iono_m = row.iono_m, sat.tropo_m = row.tropo_m, sat.sigma_m = std::sqrt(row.var_m2);
    sat.used = s.used[i];
    sat.excluded = !active[i];
    if (row.usable) {
      const auto clk = s.clock_m.find(clockSystem(sat.sys));
      sat.residual_m = cands[i].obs->pseudorange_m - row.predicted_m - (clk == s.clock_m.end() ? 0.0 : clk->second);
    }
    if (sat.used) r.clock_bias_m[clockSystem(sat.sys)] = s.clock_m.at(clockSystem(sat.sys));
    r.sats.push_back(sat);
  }
}

}  // namespace

double chiSquareThreshold(int dof, double p) {
  // Standard-normal upper quantile z with Q(z) = p, by bisection on erfc.
  double lo = -10.0, hi = 10.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(mid / std::sqrt(2.0)) > p ? lo : hi) = mid;
  }
  const double z = 0.5 * (lo + hi), k = static_cast<double>(dof);
  const double c = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - c + z * std::sqrt(c), 3);
}

SppResult solveSpp(const GnssEpoch& epoch, const NavData& nav, const SppOptions& opt,
                   const Eigen::Vector3d* initial_ecef_m) {
  SppResult res;
  res.gps_time_s = epoch.gps_time_s;
  const std::vector<SppCandidate> cands = gatherCandidates(epoch, nav, opt);
  std::vector<bool> active(cands.size(), true);
  LsqState s;
  if (initial_ecef_m) s.pos = *initial_ecef_m;
  for (int excl = 0;; ++excl) {
    const std::string err = solveLsq(cands, active, nav, opt, s);
    if (!err.empty()) {
      res.status = err;
      return res;
    }
    const int dof = s.n - s.nx;
    if (!opt.raim || dof < 1 || s.chi2 <= chiSquareThreshold(dof, opt.raim_false_alarm)) break;
    if (excl >= opt.raim_max_exclusions || dof < 2) {
      res.raim_ok = false;
      break;
    }
    int worst = -1, k = 0;
    double worst_v = -1.0;
    for (std::size_t i = 0; i < cands.size(); ++i) {
      if (!s.used[i]) continue;
      if (std::abs(s.std_resid(k)) > worst_v) worst_v = std::abs(s.std_resid(k)), worst = static_cast<int>(i);
      ++k;
    }
    active[worst] = false;
    ++res.n_excluded;
  }
  fillResult(cands, active, s, res);
  computeDop(s.rows, s.used, res);
  detail::solveVelocity(cands, s.used, nav, opt, res);
  res.valid = true;
  res.status = res.raim_ok ? "ok" : "ok (RAIM test failed)";
  return res;
}

}  // namespace gf::gnss
