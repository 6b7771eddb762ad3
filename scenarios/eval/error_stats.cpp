#include "scenarios/eval/error_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gf::eval {

ErrorStats computeStats(std::vector<double> e) {
  ErrorStats s;
  s.count = e.size();
  if (e.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.rmse = s.mean = s.median = s.std = s.min = s.max = nan;
    return s;
  }
  const double n = static_cast<double>(e.size());
  double sum = 0.0, sq = 0.0;
  for (double v : e) {
    sum += v;
    sq += v * v;
  }
  s.mean = sum / n;
  s.rmse = std::sqrt(sq / n);
  double var = 0.0;
  for (double v : e) var += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(var / n);
  std::sort(e.begin(), e.end());
  s.min = e.front();
  s.max = e.back();
  const std::size_t m = e.size() / 2;
  s.median = e.size() % 2 == 1 ? e[m] : 0.5 * (e[m - 1] + e[m]);
  return s;
}

nlohmann::json ErrorStats::toJson() const {
  nlohmann::json j;
  j["count"] = count;
  const auto val = [this](double v) { return count == 0 ? nlohmann::json() : nlohmann::json(v); };
  j["rmse"] = val(rmse);
  j["mean"] = val(mean);
  j["median"] = val(median);
  j["std"] = val(std);
  j["min"] = val(min);
  j["max"] = val(max);
  return j;
}

double rotationAngleDeg(const Eigen::Quaterniond& q) {
  const double angle = 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
  return angle * 180.0 / M_PI;
}

}  // namespace gf::eval
