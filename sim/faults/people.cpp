#include "sim/faults/people.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace gf::sim {

PeopleMover::PeopleMover(const mjModel* m) {
  const std::string prefix = "gf_person_";
  for (int b = 0; b < m->nbody; ++b) {
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (!name || std::strncmp(name, prefix.c_str(), prefix.size()) != 0) continue;
    const std::string path = std::string(name) + "_path";
    const int n = mj_name2id(m, mjOBJ_NUMERIC, path.c_str());
    if (n < 0) continue;
    if (m->body_mocapid[b] < 0 || m->numeric_size[n] != 6) {
      throw std::runtime_error("sim: walker " + std::string(name) +
                               " must be a mocap body with a 6-number " + path);
    }
    const mjtNum* v = m->numeric_data + m->numeric_adr[n];
    if (!(v[4] > 0)) throw std::runtime_error("sim: " + path + ": period must be > 0");
    walkers_.push_back({b, m->body_mocapid[b], v[0], v[1], v[2], v[3], v[4], v[5]});
  }
}

std::vector<int> PeopleMover::bodyIds() const {
  std::vector<int> ids;
  for (const Walker& w : walkers_) ids.push_back(w.body);
  return ids;
}

cv::Mat PeopleMover::movingMask(const cv::Mat& segment_id32s, bool moving) const {
  cv::Mat mask = cv::Mat::zeros(segment_id32s.size(), CV_8UC1);
  if (!moving) return mask;
  for (const Walker& w : walkers_) mask.setTo(255, segment_id32s == w.body);
  return mask;
}

void PeopleMover::apply(mjData* d, double t_s, bool visible) const {
  for (const Walker& w : walkers_) {
    const double th = 2 * M_PI * t_s / w.period_s + w.phase_rad;
    mjtNum* p = d->mocap_pos + 3 * w.mocap;
    p[0] = w.cx + w.rx * std::cos(th);
    p[1] = w.cy + w.ry * std::sin(th);
    p[2] = visible ? 0.0 : -park_depth_m;
    // Velocity direction (d/dth of the ellipse; counter-clockwise travel).
    const double yaw = std::atan2(w.ry * std::cos(th), -w.rx * std::sin(th));
    mjtNum* q = d->mocap_quat + 4 * w.mocap;
    q[0] = std::cos(yaw / 2);
    q[1] = q[2] = 0;
    q[3] = std::sin(yaw / 2);
  }
}

}  // namespace gf::sim
