#include "scenarios/eval/rpe.hpp"

#include <algorithm>
#include <cmath>

#include "estimator/io/strict_yaml.hpp"

namespace gf::eval {
namespace {

constexpr double kKeyEps = 1e-9;  // slack so that accumulated sums hitting Δ exactly count

/// j for start i under FirstBeyond, or key.size() when none.
std::size_t firstBeyond(const std::vector<double>& key, std::size_t i, double delta) {
  const double target = key[i] + delta - kKeyEps * std::max(1.0, delta);
  return static_cast<std::size_t>(
      std::lower_bound(key.begin() + static_cast<std::ptrdiff_t>(i) + 1, key.end(), target) -
      key.begin());
}

/// j for start i under Nearest, or key.size() when none within tolerance.
std::size_t nearest(const std::vector<double>& key, std::size_t i, double delta, double tol) {
  std::size_t j = firstBeyond(key, i, delta);
  std::size_t best = key.size();
  double best_res = INFINITY;
  for (std::size_t c : {j - 1, j}) {
    if (c <= i || c >= key.size()) continue;
    const double res = std::abs(key[c] - key[i] - delta);
    if (res < best_res) {
      best_res = res;
      best = c;
    }
  }
  return best_res <= tol * delta ? best : key.size();
}

}  // namespace

std::string toString(RpeUnit unit) { return unit == RpeUnit::Metres ? "m" : "s"; }
std::string toString(RpePairing p) {
  return p == RpePairing::FirstBeyond ? "first_beyond" : "nearest";
}

RpePairing parseRpePairing(const std::string& name) {
  if (name == "first_beyond") return RpePairing::FirstBeyond;
  if (name == "nearest") return RpePairing::Nearest;
  throw InputError("RPE pairing '" + name + "': expected first_beyond or nearest");
}

std::vector<double> cumulativeDistance(const std::vector<StampedPose>& traj) {
  std::vector<double> d(traj.size(), 0.0);
  for (std::size_t i = 1; i < traj.size(); ++i)
    d[i] = d[i - 1] + (traj[i].T.p - traj[i - 1].T.p).norm();
  return d;
}

std::vector<std::pair<std::size_t, std::size_t>> rpePairs(const std::vector<double>& key,
                                                          double delta, RpePairing pairing,
                                                          double rel_tol) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i + 1 < key.size(); ++i) {
    const std::size_t j = pairing == RpePairing::FirstBeyond ? firstBeyond(key, i, delta)
                                                             : nearest(key, i, delta, rel_tol);
    if (j < key.size()) pairs.emplace_back(i, j);
  }
  return pairs;
}

RpeResult relativePoseError(const std::vector<StampedPose>& gt,
                            const std::vector<StampedPose>& est, RpeUnit unit, double delta,
                            RpePairing pairing, double rel_tol) {
  std::vector<double> key;
  if (unit == RpeUnit::Metres) {
    key = cumulativeDistance(gt);
  } else {
    for (const auto& g : gt) key.push_back(g.t);
  }
  std::vector<double> et, er;
  for (const auto& [i, j] : rpePairs(key, delta, pairing, rel_tol)) {
    const Pose Q_rel = gt[i].T.inverse() * gt[j].T;
    const Pose P_rel = est[i].T.inverse() * est[j].T;
    const Pose E = Q_rel.inverse() * P_rel;
    et.push_back(E.p.norm());
    er.push_back(rotationAngleDeg(E.q));
  }
  RpeResult r;
  r.unit = unit;
  r.delta = delta;
  r.trans_m = computeStats(std::move(et));
  r.rot_deg = computeStats(std::move(er));
  return r;
}

}  // namespace gf::eval
