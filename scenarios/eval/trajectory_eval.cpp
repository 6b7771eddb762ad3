#include "scenarios/eval/trajectory_eval.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "estimator/io/strict_yaml.hpp"
#include "scenarios/eval/association.hpp"

namespace gf::eval {
namespace {

void checkPositive(double v, const std::string& what) {
  if (!(std::isfinite(v) && v > 0.0))
    throw InputError("evaluation option " + what + ": expected a positive number, got " +
                     std::to_string(v));
}

void checkOptions(const EvalOptions& o) {
  checkPositive(o.max_dt, "max_dt");
  for (double d : o.rpe_distances) checkPositive(d, "rpe_distances");
  for (double d : o.rpe_deltas_s) checkPositive(d, "rpe_deltas_s");
  checkPositive(o.rpe_rel_tol, "rpe_rel_tol");
}

std::string span(const std::vector<StampedPose>& t) {
  if (t.empty()) return "[empty]";
  std::ostringstream s;
  s.precision(12);
  s << "[" << t.front().t << ", " << t.back().t << "] s";
  return s.str();
}

void checkOverlap(const Association& a, const std::vector<StampedPose>& gt,
                  const std::vector<StampedPose>& est, double max_dt) {
  if (a.est.size() >= 3) return;
  std::ostringstream s;
  s << "no overlap: only " << a.est.size() << " of " << est.size()
    << " estimate poses have a ground-truth pose within max_dt = " << max_dt
    << " s (need at least 3); ground truth spans " << span(gt) << ", estimate spans " << span(est);
  throw InputError(s.str());
}

std::vector<Eigen::Vector3d> positions(const std::vector<StampedPose>& t) {
  std::vector<Eigen::Vector3d> p;
  p.reserve(t.size());
  for (const auto& sp : t) p.push_back(sp.T.p);
  return p;
}

/// ATE translation and rotation errors, per matched pose.
void absoluteErrors(EvalResult& r) {
  std::vector<double> et, er;
  for (std::size_t i = 0; i < r.gt_matched.size(); ++i) {
    const Pose& g = r.gt_matched[i].T;
    const Pose& e = r.est_aligned[i].T;
    et.push_back((g.p - e.p).norm());
    er.push_back(rotationAngleDeg(g.q.conjugate() * e.q));
  }
  r.ate_trans_m = computeStats(std::move(et));
  r.ate_rot_deg = computeStats(std::move(er));
}

/// Spread of the truth about the axis the alignment's rotation is least determined by, m (see
/// EvalOptions::ill_posed_leverage_deg).
double leverSpread(const std::vector<Eigen::Vector3d>& gt, AlignMode mode) {
  const Eigen::Matrix3d cov = positionCovariance(gt);
  if (mode == AlignMode::POSYAW) return std::sqrt(std::max(0.0, cov(0, 0) + cov(1, 1)));
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvalues();  // ascending
  return std::sqrt(std::max(0.0, ev(0) + ev(1)));
}

void rpes(EvalResult& r, const EvalOptions& options) {
  for (double d : options.rpe_distances)
    r.rpe.push_back(relativePoseError(r.gt_matched, r.est_aligned, RpeUnit::Metres, d,
                                      options.rpe_pairing, options.rpe_rel_tol));
  for (double d : options.rpe_deltas_s)
    r.rpe.push_back(relativePoseError(r.gt_matched, r.est_aligned, RpeUnit::Seconds, d,
                                      options.rpe_pairing, options.rpe_rel_tol));
}

}  // namespace

EvalResult evaluate(const std::vector<StampedPose>& gt, const std::vector<StampedPose>& est,
                    const EvalOptions& options) {
  checkOptions(options);
  Association a = associate(gt, est, options.max_dt);
  checkOverlap(a, gt, est, options.max_dt);

  EvalResult r;
  r.options = options;
  r.gt_poses = gt.size();
  r.est_poses = est.size();
  r.matched = a.est.size();
  r.interpolated = a.interpolated;
  r.gt_length_m = cumulativeDistance(gt).back();
  r.matched_length_m = cumulativeDistance(a.gt).back();
  r.matched_duration_s = a.est.back().t - a.est.front().t;

  const std::vector<Eigen::Vector3d> p_gt = positions(a.gt);
  r.alignment = align(positions(a.est), p_gt, options.align);
  const bool rigid = options.align == AlignMode::SE3 || options.align == AlignMode::POSYAW;
  if (rigid && secondaryExtent(p_gt) < options.degenerate_extent_m) {
    std::vector<Pose> pe, pg;
    for (std::size_t i = 0; i < a.est.size(); ++i) {
      pe.push_back(a.est[i].T);
      pg.push_back(a.gt[i].T);
    }
    r.alignment = alignFromOrientations(pe, pg, options.align == AlignMode::POSYAW);
    r.rotation_from_orientations = true;
  }
  const double spread = leverSpread(p_gt, options.align);
  r.gt_matched = std::move(a.gt);
  r.est_aligned.reserve(a.est.size());
  for (const auto& e : a.est) r.est_aligned.push_back({e.t, r.alignment.apply(e.T)});
  absoluteErrors(r);
  if (options.align != AlignMode::NONE && !r.rotation_from_orientations) {
    // A yaw trades only against horizontal error; a full rotation against all of it.
    double sq = 0;
    for (std::size_t i = 0; i < r.gt_matched.size(); ++i) {
      const Eigen::Vector3d e = r.est_aligned[i].T.p - r.gt_matched[i].T.p;
      sq += options.align == AlignMode::POSYAW ? e.head<2>().squaredNorm() : e.squaredNorm();
    }
    const double residual = std::sqrt(sq / static_cast<double>(std::max<std::size_t>(1, r.gt_matched.size())));
    r.rotation_leverage_deg = std::atan2(residual, spread) * 180.0 / M_PI;
    r.alignment_ill_posed = r.rotation_leverage_deg > options.ill_posed_leverage_deg;
  }
  rpes(r, options);
  return r;
}

}  // namespace gf::eval
