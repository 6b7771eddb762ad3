#include "estimator/gnss_fusion/global_init.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "estimator/gnss/geodesy.hpp"

namespace gf::gnss_fusion {

EnuReference enuReferenceAt(const Eigen::Vector3d& ref_ecef) {
  EnuReference r;
  r.ref_ecef = ref_ecef;
  const gnss::Geodetic g = gnss::ecefToGeodetic(ref_ecef);
  r.R_ecef_enu = gnss::enuFromEcefRotation(g.lat_rad, g.lon_rad).transpose();
  return r;
}

bool yawFromDoppler(const std::vector<InitSample>& samples, const EnuReference& ref,
                    GlobalInitResult& out) {
  // rr - los.vs + sdrift = -(c*A + s*B + gz*vz) + d_k, with g = los in ENU.
  const int K = static_cast<int>(samples.size());
  std::vector<Eigen::VectorXd> rows;
  std::vector<double> rhs;
  for (int k = 0; k < K; ++k)
    for (const SatMeas& s : samples[k].epoch.sats) {
      if (!s.usable() || !s.has_doppler) continue;
      const Eigen::Vector3d g = ref.R_ecef_enu.transpose() * s.los;
      const Eigen::Vector3d& v = samples[k].v_w;
      const double w = 1.0 / s.sigma_rr_mps;
      Eigen::VectorXd row = Eigen::VectorXd::Zero(2 + K);
      row(0) = -(g.x() * v.x() + g.y() * v.y()) * w;
      row(1) = -(g.y() * v.x() - g.x() * v.y()) * w;
      row(2 + k) = w;
      rows.push_back(row);
      rhs.push_back((s.rr_mps - s.los.dot(s.sat_vel) + s.sat_drift_mps + g.z() * v.z()) * w);
    }
  if (static_cast<int>(rows.size()) < K + 4) return false;
  Eigen::MatrixXd A(rows.size(), 2 + K);
  Eigen::VectorXd b(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) A.row(static_cast<long>(i)) = rows[i].transpose(), b(static_cast<long>(i)) = rhs[i];
  const Eigen::VectorXd x = A.colPivHouseholderQr().solve(b);
  out.yaw_scale = std::hypot(x(0), x(1));
  out.yaw_rad = std::atan2(x(1), x(0));
  out.drift_mps.assign(x.data() + 2, x.data() + 2 + K);
  // Residuals with the unit-norm rotation.
  Eigen::VectorXd xu = x;
  xu(0) = std::cos(out.yaw_rad), xu(1) = std::sin(out.yaw_rad);
  out.dopp_rms_mps = std::sqrt((A * xu - b).squaredNorm() / static_cast<double>(rows.size()));
  return true;
}

namespace {

// One Gauss-Newton step of step 3; returns the weighted residual RMS before the step (-1 when
// there are too few pseudoranges).
double anchorStep(const std::vector<InitSample>& samples, GlobalInitResult& out) {
  struct Row {
    Eigen::RowVector3d j_anchor;
    int clock_col;
    double w, rhs;
  };
  std::vector<std::pair<int, int>> cols;  // (sample, group) of clock column 3 + index
  std::vector<Row> rows;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Eigen::Vector3d enu = rotZ(out.yaw_rad, samples[k].p_w) + out.anchor_enu;
    const Eigen::Vector3d rx = out.ref.ref_ecef + out.ref.R_ecef_enu * enu;
    for (const SatMeas& s : samples[k].epoch.sats) {
      if (!s.usable()) continue;
      const std::pair<int, int> key(static_cast<int>(k), clockGroup(s.sys));
      auto it = std::find(cols.begin(), cols.end(), key);
      if (it == cols.end()) it = cols.insert(cols.end(), key);
      const double w = 1.0 / s.sigma_pr_m;
      const Eigen::Vector3d los = (s.sat_pos - rx).normalized();
      const double clk = out.clock_m[k][key.second];
      rows.push_back({-(out.ref.R_ecef_enu.transpose() * los).transpose() * w,
                      3 + static_cast<int>(it - cols.begin()), w, (s.pr_m - modelRange(s, rx) - clk) * w});
    }
  }
  const int n = static_cast<int>(rows.size()), nx = 3 + static_cast<int>(cols.size());
  if (n < nx + 1) return -1;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, nx);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    A.block<1, 3>(i, 0) = rows[i].j_anchor;
    A(i, rows[i].clock_col) = rows[i].w;
    b(i) = rows[i].rhs;
  }
  const Eigen::VectorXd dx = A.colPivHouseholderQr().solve(b);
  out.anchor_enu += dx.head<3>();
  for (std::size_t c = 0; c < cols.size(); ++c)
    out.clock_m[cols[c].first][cols[c].second] += dx(3 + static_cast<long>(c));
  return std::sqrt(b.squaredNorm() / n);
}

}  // namespace

bool refineAnchor(const std::vector<InitSample>& samples, GlobalInitResult& out) {
  out.clock_m.assign(samples.size(), {});
  // Start: the anchor that maps the local positions onto the SPP fixes on average.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& s : samples)
    sum += out.ref.R_ecef_enu.transpose() * (s.spp_ecef - out.ref.ref_ecef) - rotZ(out.yaw_rad, s.p_w);
  out.anchor_enu = sum / static_cast<double>(samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k)
    for (const SatMeas& s : samples[k].epoch.sats)
      if (s.usable()) {
        const Eigen::Vector3d rx = out.ref.ref_ecef + out.ref.R_ecef_enu * (rotZ(out.yaw_rad, samples[k].p_w) + out.anchor_enu);
        out.clock_m[k][clockGroup(s.sys)] = s.pr_m - modelRange(s, rx);
      }
  double rms = -1;
  for (int it = 0; it < 6; ++it) {
    rms = anchorStep(samples, out);
    if (rms < 0) return false;
  }
  out.pr_rms_m = rms;
  return true;
}

GlobalInitResult globalInit(const std::vector<InitSample>& samples) {
  GlobalInitResult r;
  if (samples.size() < 2) {
    r.status = "too few epochs";
    return r;
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& s : samples) mean += s.spp_ecef;
  r.ref = enuReferenceAt(mean / static_cast<double>(samples.size()));
  if (!yawFromDoppler(samples, r.ref, r)) {
    r.status = "too few Dopplers";
    return r;
  }
  if (r.yaw_scale < 0.5 || r.yaw_scale > 1.5) {
    r.status = "yaw not observable (scale " + std::to_string(r.yaw_scale) + ")";
    return r;
  }
  if (!refineAnchor(samples, r)) {
    r.status = "too few pseudoranges";
    return r;
  }
  r.ok = true;
  r.status = "ok";
  return r;
}

}  // namespace gf::gnss_fusion
