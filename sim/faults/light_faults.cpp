#include "sim/faults/light_faults.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/faults/fault_params.hpp"

namespace gf::sim {

LightFaults::LightFaults(const std::vector<FaultSpec>& faults) {
  for (const FaultSpec& f : faults)
    if (f.type == "light_change") faults_.push_back(f);
}

void LightFaults::bind(const mjModel* m) {
  const int n = 3 * m->nlight;
  ambient_.assign(m->light_ambient, m->light_ambient + n);
  diffuse_.assign(m->light_diffuse, m->light_diffuse + n);
  specular_.assign(m->light_specular, m->light_specular + n);
  for (int i = 0; i < 3; ++i) {
    head_ambient_[i] = m->vis.headlight.ambient[i];
    head_diffuse_[i] = m->vis.headlight.diffuse[i];
  }
  applied_ = 1.0;
  bound_ = true;
}

double LightFaults::scale(double t_s) const {
  double s = 1.0;
  for (const FaultSpec& f : faults_) {
    if (t_s < f.start_s || t_s >= f.end_s) continue;
    const double k = faultParam(f, "scale", 0.05), period = faultParam(f, "period_s", 0.0);
    if (period <= 0) {
      s *= k;
    } else {
      const double phase = std::fmod(t_s - f.start_s, period);
      if (phase < 0.5 * period) s *= k;
    }
  }
  return s;
}

void LightFaults::apply(mjModel* m, double t_s) {
  if (faults_.empty()) return;
  if (!bound_) throw std::logic_error("LightFaults::apply before bind");
  const double s = scale(t_s);
  if (s == applied_) return;
  const float f = static_cast<float>(s);
  for (std::size_t i = 0; i < ambient_.size(); ++i) {
    m->light_ambient[i] = ambient_[i] * f;
    m->light_diffuse[i] = diffuse_[i] * f;
    m->light_specular[i] = specular_[i] * f;
  }
  for (int i = 0; i < 3; ++i) {
    m->vis.headlight.ambient[i] = head_ambient_[i] * f;
    m->vis.headlight.diffuse[i] = head_diffuse_[i] * f;
  }
  applied_ = s;
}

}  // namespace gf::sim
