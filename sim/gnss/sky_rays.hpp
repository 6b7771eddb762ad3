// Line of sight from the antenna to a satellite through the MuJoCo world: a ray (mj_ray)
// toward the satellite. Any geom hit blocks the signal (building, roof, wall), except geoms
// of NLOS material (name or material name starting with one of the configured prefixes, e.g.
// "tree_crown", "glass"): those are crossed with an attenuated, delayed (NLOS) signal and the
// ray continues behind them. Invisible geoms (alpha 0) are ignored by mj_ray.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "sim/gnss/gnss_receiver.hpp"

namespace gf::sim {

class SkyRayCaster {
 public:
  /// exclude_body: the robot's body (its antenna and mast); nlos_prefixes: NLOS material.
  SkyRayCaster(const mjModel* m, int exclude_body, const std::vector<std::string>& nlos_prefixes);

  /// What a ray from p_w (world, m) along the unit vector dir_w meets.
  SkyRay cast(const mjModel* m, const mjData* d, const Eigen::Vector3d& p_w,
              const Eigen::Vector3d& dir_w) const;

  int nlosGeomCount() const;
  bool isNlosGeom(int geom_id) const { return nlos_[static_cast<std::size_t>(geom_id)] != 0; }

 private:
  std::vector<char> nlos_;  // per geom: NLOS material
  int exclude_body_;
};

}  // namespace gf::sim
