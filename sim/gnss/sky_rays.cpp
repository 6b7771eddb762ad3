#include "sim/gnss/sky_rays.hpp"

#include <algorithm>

namespace gf::sim {
namespace {

bool startsWithAny(const char* name, const std::vector<std::string>& prefixes) {
  if (!name || !*name) return false;
  const std::string n(name);
  return std::any_of(prefixes.begin(), prefixes.end(),
                     [&](const std::string& p) { return !p.empty() && n.rfind(p, 0) == 0; });
}

}  // namespace

SkyRayCaster::SkyRayCaster(const mjModel* m, int exclude_body,
                           const std::vector<std::string>& nlos_prefixes)
    : nlos_(static_cast<std::size_t>(m->ngeom), 0), exclude_body_(exclude_body) {
  for (int g = 0; g < m->ngeom; ++g) {
    const int mat = m->geom_matid[g];
    const bool by_name = startsWithAny(mj_id2name(m, mjOBJ_GEOM, g), nlos_prefixes);
    const bool by_mat = mat >= 0 && startsWithAny(mj_id2name(m, mjOBJ_MATERIAL, mat), nlos_prefixes);
    nlos_[static_cast<std::size_t>(g)] = (by_name || by_mat) ? 1 : 0;
  }
}

int SkyRayCaster::nlosGeomCount() const {
  return static_cast<int>(std::count(nlos_.begin(), nlos_.end(), 1));
}

SkyRay SkyRayCaster::cast(const mjModel* m, const mjData* d, const Eigen::Vector3d& p_w,
                          const Eigen::Vector3d& dir_w) const {
  SkyRay out;
  mjtNum pnt[3] = {p_w.x(), p_w.y(), p_w.z()};
  const mjtNum vec[3] = {dir_w.x(), dir_w.y(), dir_w.z()};
  int exclude = exclude_body_;
  int last_nlos = -1;
  for (int hop = 0; hop < 16; ++hop) {
    int geom = -1;
    const mjtNum x = mj_ray(m, d, pnt, vec, nullptr, 1, exclude, &geom);
    if (x < 0 || geom < 0) break;  // open sky from here on
    if (!isNlosGeom(geom)) {
      out.path = SignalPath::Blocked;
      return out;
    }
    if (geom != last_nlos) ++out.nlos_crossings;  // re-hits of the same geom (its far side) count once
    last_nlos = geom;
    const int body = m->geom_bodyid[geom];
    exclude = body > 0 ? body : exclude_body_;  // a geom of the world body cannot be excluded
    for (int k = 0; k < 3; ++k) pnt[k] += (x + 1e-4) * vec[k];
  }
  out.path = out.nlos_crossings > 0 ? SignalPath::NLOS : SignalPath::LOS;
  return out;
}

}  // namespace gf::sim
