// Receiver velocity and clock drift from Doppler (part of the SPP, see spp.hpp).
#include <cmath>

#include <Eigen/Dense>

#include "estimator/gnss/spp_model.hpp"

namespace gf::gnss::detail {
namespace {

// Range rate predicted without the receiver terms: e.(v_sat) - c*dts_dot + Sagnac rate, m/s.
double rangeRateModel(const SppRow& row, const SppCandidate& c, const Eigen::Vector3d& rx,
                      const Eigen::Vector3d& v_rx) {
  const Eigen::Vector3d& ps = row.sat_pos;
  const Eigen::Vector3d& vs = row.sat_vel;
  const double sagnac_rate = kOmegaEarthWgs84 / kSpeedOfLight *
                             (vs.y() * rx.x() + ps.y() * v_rx.x() - vs.x() * rx.y() - ps.x() * v_rx.y());
  return row.los.dot(vs) - kSpeedOfLight * c.tx.state.clock_drift_sps + sagnac_rate;
}

}  // namespace

void solveVelocity(const std::vector<SppCandidate>& cands, const std::vector<bool>& used,
                   const NavData& nav, const SppOptions& opt, SppResult& res) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < cands.size(); ++i)
    if (used[i] && cands[i].obs->doppler_hz != 0.0) idx.push_back(i);
  if (idx.size() < 4) return;
  std::vector<SppRow> rows;
  for (std::size_t i : idx) rows.push_back(modelPseudorange(cands[i], res.pos_ecef_m, nav, opt));
  Eigen::Vector4d x = Eigen::Vector4d::Zero();  // v_rx (m/s), c * drift (m/s)
  const int n = static_cast<int>(idx.size());
  Eigen::MatrixXd a(n, 4);
  Eigen::VectorXd b(n);
  for (int it = 0; it < 4; ++it) {  // the Sagnac rate depends (weakly) on v_rx
    for (int k = 0; k < n; ++k) {
      const SppCandidate& c = cands[idx[k]];
      const double lambda = kSpeedOfLight / c.obs->frequency_hz;
      const double observed = -lambda * c.obs->doppler_hz;  // RINEX: positive when approaching
      const double sin_el = std::max(std::sin(rows[k].azel.el_rad), 0.05);
      const double s2 = opt.doppler_sigma_mps * opt.doppler_sigma_mps;
      const double w = 1.0 / std::sqrt(s2 + s2 / (sin_el * sin_el));
      const Eigen::Vector3d v_rx = x.head<3>();
      a.row(k) << -rows[k].los.transpose() * w, w;
      b(k) = (observed - rangeRateModel(rows[k], c, res.pos_ecef_m, v_rx) + rows[k].los.dot(v_rx) - x(3)) * w;
    }
    x += a.colPivHouseholderQr().solve(b);
  }
  res.vel_ecef_mps = x.head<3>();
  res.clock_drift_mps = x(3);
  res.vel_valid = true;
  for (int k = 0; k < n; ++k) {
    const SppCandidate& c = cands[idx[k]];
    const double observed = -kSpeedOfLight / c.obs->frequency_hz * c.obs->doppler_hz;
    const double model = rangeRateModel(rows[k], c, res.pos_ecef_m, res.vel_ecef_mps) -
                         rows[k].los.dot(res.vel_ecef_mps) + x(3);
    for (auto& s : res.sats)
      if (s.sys == c.obs->sys && s.prn == c.obs->prn) s.doppler_residual_mps = observed - model;
  }
}

}  // namespace gf::gnss::detail
