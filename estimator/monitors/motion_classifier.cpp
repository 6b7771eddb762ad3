#include "estimator/monitors/motion_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gf {

nlohmann::json MotionVotes::toJson() const {
  nlohmann::json j = {{"glrt", glrt},           {"imu_still", imu_still},
                      {"votes", votes},         {"available", available}};
  if (has_wheel) {
    j["wheel_m"] = wheel_m;
    j["wheel_still"] = wheel_still;
  }
  if (has_visual) {
    j["parallax_px"] = parallax_px;
    j["visual_still"] = visual_still;
    j["n_common"] = n_common;
  }
  return j;
}

double glrtStatistic(const std::vector<ImuSample>& imu, const Eigen::Vector3d& bg,
                     const MotionClassifierOptions& o) {
  if (imu.size() < 2) return std::numeric_limits<double>::infinity();
  Eigen::Vector3d a_mean = Eigen::Vector3d::Zero();
  for (const auto& s : imu) a_mean += s.acc;
  a_mean /= static_cast<double>(imu.size());
  if (a_mean.norm() < 1e-6) return std::numeric_limits<double>::infinity();  // free fall
  const Eigen::Vector3d g_dir = o.gravity * a_mean.normalized();
  const double ia = 1.0 / (o.acc_sigma * o.acc_sigma), iw = 1.0 / (o.gyr_sigma * o.gyr_sigma);
  double sum = 0;
  for (const auto& s : imu) sum += (s.acc - g_dir).squaredNorm() * ia + (s.gyro - bg).squaredNorm() * iw;
  return sum / static_cast<double>(imu.size());
}

double wheelDisplacement(const std::vector<WheelSample>& wheel) {
  double d = 0;
  for (std::size_t k = 1; k < wheel.size(); ++k)
    d += 0.5 * (wheel[k].v_mps + wheel[k - 1].v_mps) * toSec(wheel[k].t_ns - wheel[k - 1].t_ns);
  return std::abs(d);
}

MotionVotes classifyMotion(const std::vector<ImuSample>& imu, const Eigen::Vector3d& bg,
                           const std::vector<WheelSample>& wheel, double parallax_px,
                           int n_common, const MotionClassifierOptions& o) {
  MotionVotes m;
  m.glrt = glrtStatistic(imu, bg, o);
  m.imu_still = m.glrt < o.glrt_threshold;
  m.available = 1;
  m.votes = m.imu_still ? 1 : 0;
  m.has_wheel = wheel.size() >= 2;
  if (m.has_wheel) {
    m.wheel_m = wheelDisplacement(wheel);
    m.wheel_still = m.wheel_m < o.wheel_disp_m;
    ++m.available;
    m.votes += m.wheel_still ? 1 : 0;
  }
  m.n_common = n_common;
  m.has_visual = n_common >= o.min_parallax_features;
  if (m.has_visual) {
    m.parallax_px = parallax_px;
    m.visual_still = parallax_px < o.parallax_px;
    ++m.available;
    m.votes += m.visual_still ? 1 : 0;
  }
  m.stationary = m.votes >= std::min(2, m.available);
  return m;
}

bool stillInterval(const MotionVotes& m, const MotionVotes& raw, bool anomaly) {
  if (anomaly && !raw.has_visual && raw.imu_still && raw.has_wheel && raw.wheel_still) return true;
  return m.stationary && !(anomaly && !m.has_visual);
}

}  // namespace gf
