// light_change: the scene's lights switched or flickering (parameters:
// sim/faults/fault_params.hpp). Every light's ambient, diffuse and specular colour and the
// headlight's ambient and diffuse are set to nominal * scale(t); the renderer reads them from
// the model at each frame, so the change is physical (shading, not an image filter) and the
// camera's exposure model then sees a darker (noisier after gain) scene.
//   scale(t) = product over active light_change windows of
//              scale                      when period_s = 0 (switched for the whole window)
//              scale / 1 (square wave)    when period_s > 0: scale for the first half of each
//                                         period counted from the window start, 1 otherwise
#pragma once

#include <vector>

#include <mujoco/mujoco.h>

#include "sim/sim_config.hpp"

namespace gf::sim {

class LightFaults {
 public:
  explicit LightFaults(const std::vector<FaultSpec>& faults);

  bool empty() const { return faults_.empty(); }
  /// Keeps the nominal light colours of the compiled model.
  void bind(const mjModel* m);
  /// Light scale factor at t_s (1 outside every window).
  double scale(double t_s) const;
  /// Sets the model's lights for t_s (writes only when the factor changes). Needs bind().
  void apply(mjModel* m, double t_s);

 private:
  std::vector<FaultSpec> faults_;
  std::vector<float> ambient_, diffuse_, specular_;  // nlight x 3, nominal
  float head_ambient_[3] = {0, 0, 0}, head_diffuse_[3] = {0, 0, 0};
  double applied_ = 1.0;  // factor currently in the model
  bool bound_ = false;
};

}  // namespace gf::sim
