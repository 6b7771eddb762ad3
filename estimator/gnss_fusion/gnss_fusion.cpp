#include "estimator/gnss_fusion/gnss_fusion.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <ceres/loss_function.h>

#include "estimator/gnss/spp.hpp"

namespace gf {

using namespace gnss_fusion;

namespace {

constexpr double kWeakClockSigmaM = 1e3;    // weak prior on clock blocks, m
constexpr double kWeakDriftSigmaMps = 1e2;  // weak prior on drift blocks, m/s
constexpr double kEpochKeepS = 60.0;        // epochs older than this are dropped, s

}  // namespace

GnssFusion::GnssFusion(const GnssFusionOptions& opt, const Eigen::Vector3d& lever_i)
    : opt_(opt), lever_i_(lever_i), degraded_(opt.degraded_min_sats, opt.degraded_after_s) {}

void GnssFusion::addEpoch(const GnssEpoch& e) {
  if (!nav_) return;
  Buffered b;
  b.raw = e;
  gnss::SppOptions so;
  so.elevation_mask_deg = opt_.use_elevation_mask ? opt_.elevation_mask_deg : 0.0;
  so.min_cn0_dbhz = opt_.use_cn0_check ? opt_.min_cn0_dbhz : 0.0;
  const gnss::SppResult r = gnss::solveSpp(e, *nav_, so);
  b.spp_ok = r.valid && r.raim_ok;
  b.spp_ecef = r.pos_ecef_m;
  epochs_.push_back(std::move(b));
  while (!epochs_.empty() && toSec(e.t_ns - epochs_.front().raw.t_ns) > kEpochKeepS) epochs_.pop_front();
}

Eigen::Vector3d GnssFusion::antennaLocal(const Window& w, std::size_t i, double u, Eigen::Vector3d* v) const {
  const Frame& a = w[i];
  const Frame& b = w[i + 1];
  const Pose Ta = a.T_w_i(), Tb = b.T_w_i();
  if (v) *v = (1 - u) * a.v() + u * b.v();
  return (1 - u) * (Ta.p + Ta.q * lever_i_) + u * (Tb.p + Tb.q * lever_i_);
}

Eigen::Vector3d GnssFusion::toEcef(const Eigen::Vector3d& p_w) const {
  return cur_.ref.ref_ecef + cur_.ref.R_ecef_enu * (rotZ(yaw_block_[0], p_w) + cur_.anchor);
}

bool GnssFusion::bracket(const Window& w, TimeNs t, std::size_t* i, double* u) const {
  const std::size_t n = w.size();
  if (n < 2 || t < w[0].t_ns || t > w[n - 1].t_ns) return false;
  std::size_t k = 0;
  while (k + 2 < n && w[k + 1].t_ns <= t) ++k;
  *i = k;
  *u = static_cast<double>(t - w[k].t_ns) / static_cast<double>(std::max<TimeNs>(1, w[k + 1].t_ns - w[k].t_ns));
  return true;
}

void GnssFusion::screenEpoch(Buffered& b, const Window& w, std::size_t i, double u, bool gated) {
  b.screened = true;
  Eigen::Vector3d rx;
  if (initialized_) rx = toEcef(antennaLocal(w, i, u, nullptr));
  else if (b.spp_ok) rx = b.spp_ecef;
  else return;  // no position to model the satellites at: the epoch stays unused
  b.prepared = prepareEpoch(b.raw, *nav_, rx, opt_);
  std::map<int, double> pred;
  if (initialized_ && last_clock_t_ >= 0)
    for (int g = 0; g < kClockGroups; ++g)
      if (last_clock_.has[g]) pred[g] = last_clock_.bias[g] + last_clock_.drift * toSec(b.raw.t_ns - last_clock_t_);
  if (opt_.use_residual_check) {
    residualTest(b.prepared, rx, initialized_ ? &pred : nullptr, opt_);
    if (initialized_ && opt_.use_window_innovation && !pred.empty()) {
      // The clock prediction loses accuracy with the time since the last solved clock (two-state
      // clock model), so a long gap widens the test instead of rejecting every satellite.
      const double dt = std::abs(toSec(b.raw.t_ns - last_clock_t_));
      const double var = opt_.window_pred_sigma_m * opt_.window_pred_sigma_m +
                         clockBiasVariance(dt, opt_.clock_bias_rw_m, opt_.clock_drift_rw_mps);
      innovationTest(b.prepared, rx, pred, opt_.innovation_sigmas, std::sqrt(var));
    }
  }
  std::map<int, std::vector<double>> res;
  std::map<std::string, int> counts;
  for (auto& s : b.prepared.sats) {
    if (s.reject == Reject::NoEphemeris) continue;
    s.residual_m = s.pr_m - modelRange(s, rx);
    if (s.usable()) res[clockGroup(s.sys)].push_back(s.residual_m);
    ++counts[rejectName(s.reject)];
    if (!s.usable())
      emitTyped(b.raw.t_ns, ev::GnssSatelliteRejected{systemLetter(s.sys), s.prn, rejectName(s.reject),
                                                      s.el_rad * 180 / M_PI, s.residual_m});
  }
  for (auto& [g, v] : res) b.clock_seed[g] = medianOf(std::move(v));
  const int usable = b.prepared.usable();
  degraded_.addEpoch(b.raw.t_ns, b.prepared.acquiring(), usable);
  // pr_used: the pseudoranges that go into the window's factors (addFactors adds every usable
  // satellite of an initialized, ungated epoch).
  emitTyped(b.raw.t_ns,
            ev::GnssEpoch{static_cast<int>(b.raw.obs.size()), usable,
                          !initialized_ ? "not_initialized" : (gated ? "lowspeed" : "none"),
                          initialized_ && !gated ? usable : 0},
            {{"rejected", counts}});
}

GnssFusion::FrameClock& GnssFusion::clockOf(const Frame& f) { return clocks_[f.id]; }

void GnssFusion::ensureClocks(const Window& w, const std::vector<int>& groups, const Buffered* seed) {
  for (std::size_t k = 0; k < w.size(); ++k) {
    FrameClock& c = clockOf(w[k]);
    const double dt = last_clock_t_ >= 0 ? toSec(w[k].t_ns - last_clock_t_) : 0.0;
    const bool fresh = !c.has[0] && !c.has[1] && !c.has[2] && !c.has[3];
    if (fresh && last_clock_t_ >= 0) c.drift = last_clock_.drift;
    for (int g : groups) {
      if (c.has[g]) continue;
      c.has[g] = true;
      if (last_clock_.has[g]) c.bias[g] = last_clock_.bias[g] + last_clock_.drift * dt;
      else if (seed && seed->clock_seed.count(g)) c.bias[g] = seed->clock_seed.at(g);
    }
  }
}

bool GnssFusion::lowSpeed(const Window& w) {
  double sum = 0;
  for (std::size_t k = 0; k < w.size(); ++k) sum += w[k].v().head<2>().norm();
  return lowSpeedAt(w.back().t_ns, sum / static_cast<double>(std::max<std::size_t>(1, w.size())));
}

// The window's mean speed lags the robot when the window spans seconds (full-size runs: slow
// epochs right after a fast stretch were used), so an epoch is also gated by the speed at its
// own time, interpolated between the two frames that bracket it.
bool GnssFusion::epochSlow(const Window& w, std::size_t i, double u) const {
  Eigen::Vector3d v;
  antennaLocal(w, i, u, &v);
  return gatedSpeed(v.head<2>().norm());
}

void GnssFusion::addEpochFactors(ceres::Problem& p, Window& w, Buffered& b, std::size_t i, double u) {
  FrameClock& ci = clockOf(w[i]);
  FrameClock& cj = clockOf(w[i + 1]);
  for (const SatMeas& s : b.prepared.sats) {
    if (!s.usable()) continue;
    const int g = clockGroup(s.sys);
    p.AddResidualBlock(PseudorangeFactor::create(PseudorangeFactor(s.pr_m, s.sat_pos, s.corr_m, s.sigma_pr_m, u, lever_i_, cur_.ref)),
                       new ceres::HuberLoss(opt_.huber_pr), w[i].pose, w[i + 1].pose, ci.bias + g,
                       cj.bias + g, cur_.anchor.data(), yaw_block_);
    if (opt_.use_doppler && s.has_doppler)
      p.AddResidualBlock(DopplerFactor::create(DopplerFactor(s.rr_mps, s.los, s.sat_vel, s.sat_drift_mps, s.sigma_rr_mps, u, cur_.ref)),
                         new ceres::HuberLoss(opt_.huber_pr), w[i].sb, w[i + 1].sb, &ci.drift, &cj.drift, yaw_block_);
  }
  b.in_problem = true;
}

void GnssFusion::addClockFactors(ceres::Problem& p, Window& w, const std::vector<int>& groups) {
  for (std::size_t k = 0; k < w.size(); ++k) {
    FrameClock& c = clockOf(w[k]);
    for (int g : groups) p.AddResidualBlock(ScalarPrior::create(c.bias[g], kWeakClockSigmaM), nullptr, c.bias + g);
    p.AddResidualBlock(ScalarPrior::create(c.drift, kWeakDriftSigmaMps), nullptr, &c.drift);
    if (k == 0) continue;
    FrameClock& a = clockOf(w[k - 1]);
    const double dt = toSec(w[k].t_ns - w[k - 1].t_ns);
    for (int g : groups)
      p.AddResidualBlock(ClockBiasDriftFactor::create(dt, opt_.clock_bias_rw_m), nullptr, a.bias + g,
                         c.bias + g, &a.drift, &c.drift);
    p.AddResidualBlock(DriftSmoothFactor::create(dt, opt_.clock_drift_rw_mps), nullptr, &a.drift, &c.drift);
  }
}

void GnssFusion::addFactors(ceres::Problem& problem, Window& w) {
  for (auto& b : epochs_) b.in_problem = false;
  last_groups_.clear();
  anchor_prior_added_ = false;
  if (!nav_ || w.size() < 2 || !opt_.pose_coupling) return;  // anchor filter: afterSolve
  const bool gated = lowSpeed(w);
  std::vector<std::pair<Buffered*, std::pair<std::size_t, double>>> in_window;
  std::set<int> groups;
  for (auto& b : epochs_) {
    std::size_t i = 0;
    double u = 0;
    if (!bracket(w, b.raw.t_ns, &i, &u)) continue;
    if (!b.screened) {
      b.speed_gated = gated || epochSlow(w, i, u);
      screenEpoch(b, w, i, u, b.speed_gated);
    }
    if (b.prepared.sats.empty() || b.speed_gated) continue;
    in_window.push_back({&b, {i, u}});
    for (const auto& s : b.prepared.sats)
      if (s.usable()) groups.insert(clockGroup(s.sys));
  }
  // Clocks of frames that left the window are no longer needed.
  for (auto it = clocks_.begin(); it != clocks_.end();)
    it = w.indexOf(it->first) < 0 ? clocks_.erase(it) : std::next(it);
  if (!initialized_ || gated || groups.empty()) return;
  const std::vector<int> gv(groups.begin(), groups.end());
  ensureClocks(w, gv, in_window.front().first);
  if (!problem.HasParameterBlock(cur_.anchor.data())) {  // not in the marginalization prior yet
    anchor_prior_added_ = true;
    anchor_prior_a_ = cur_.anchor;
    anchor_prior_yaw_ = yaw_block_[0];
    problem.AddResidualBlock(anchorPrior(), nullptr, cur_.anchor.data(), yaw_block_);
    if (opt_.window_gauge_prior) {
      const Pose T0 = w[0].T_w_i();
      frame_prior_p_ = T0.p;
      frame_prior_yaw_ = yawOf(T0.q);
      problem.AddResidualBlock(framePrior(), nullptr, w[0].pose);
    }
  }
  last_groups_ = gv;
  for (auto& [b, iu] : in_window) addEpochFactors(problem, w, *b, iu.first, iu.second);
  addClockFactors(problem, w, gv);
}

ceres::CostFunction* GnssFusion::anchorPrior() const {
  return AnchorYawPrior::create(anchor_prior_a_, anchor_prior_yaw_, opt_.anchor_prior_m, opt_.yaw_prior_rad);
}

ceres::CostFunction* GnssFusion::framePrior() const {
  return FramePositionYawPrior::create(frame_prior_p_, frame_prior_yaw_, opt_.window_frame_prior_m,
                                       opt_.window_frame_prior_rad);
}

std::vector<Event> GnssFusion::drainEvents() {
  std::vector<Event> out;
  out.swap(events_);
  return out;
}

void GnssFusion::emit(TimeNs t, const std::string& type, nlohmann::json detail) {
  events_.emplace_back(t, type, std::move(detail));
}

}  // namespace gf
