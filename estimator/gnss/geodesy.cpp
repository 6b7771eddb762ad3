#include "estimator/gnss/geodesy.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>

namespace gf::gnss {

Geodetic ecefToGeodetic(const Eigen::Vector3d& p) {
  double lat_deg = 0.0, lon_deg = 0.0, h = 0.0;
  GeographicLib::Geocentric::WGS84().Reverse(p.x(), p.y(), p.z(), lat_deg, lon_deg, h);
  return {lat_deg * M_PI / 180.0, lon_deg * M_PI / 180.0, h};
}

Eigen::Vector3d geodeticToEcef(const Geodetic& g) {
  Eigen::Vector3d p;
  GeographicLib::Geocentric::WGS84().Forward(g.lat_rad * 180.0 / M_PI, g.lon_rad * 180.0 / M_PI,
                                             g.height_m, p.x(), p.y(), p.z());
  return p;
}

Eigen::Matrix3d enuFromEcefRotation(double lat_rad, double lon_rad) {
  const double sl = std::sin(lat_rad), cl = std::cos(lat_rad);
  const double so = std::sin(lon_rad), co = std::cos(lon_rad);
  Eigen::Matrix3d r;
  r << -so, co, 0.0,            //
      -sl * co, -sl * so, cl,   //
      cl * co, cl * so, sl;
  return r;
}

Eigen::Vector3d ecefToEnu(const Eigen::Vector3d& p, const Eigen::Vector3d& origin) {
  const Geodetic o = ecefToGeodetic(origin);
  GeographicLib::LocalCartesian local(o.lat_rad * 180.0 / M_PI, o.lon_rad * 180.0 / M_PI, o.height_m);
  const Geodetic g = ecefToGeodetic(p);
  Eigen::Vector3d enu;
  local.Forward(g.lat_rad * 180.0 / M_PI, g.lon_rad * 180.0 / M_PI, g.height_m, enu.x(), enu.y(), enu.z());
  return enu;
}

Eigen::Vector3d enuToEcef(const Eigen::Vector3d& enu, const Eigen::Vector3d& origin) {
  const Geodetic o = ecefToGeodetic(origin);
  GeographicLib::LocalCartesian local(o.lat_rad * 180.0 / M_PI, o.lon_rad * 180.0 / M_PI, o.height_m);
  double lat = 0.0, lon = 0.0, h = 0.0;
  local.Reverse(enu.x(), enu.y(), enu.z(), lat, lon, h);
  return geodeticToEcef({lat * M_PI / 180.0, lon * M_PI / 180.0, h});
}

AzEl azimuthElevation(const Eigen::Vector3d& rx, const Eigen::Vector3d& sat) {
  const Geodetic g = ecefToGeodetic(rx);
  const Eigen::Vector3d d = enuFromEcefRotation(g.lat_rad, g.lon_rad) * (sat - rx).normalized();
  AzEl ae;
  ae.el_rad = std::asin(std::clamp(d.z(), -1.0, 1.0));
  ae.az_rad = std::atan2(d.x(), d.y());
  if (ae.az_rad < 0.0) ae.az_rad += 2.0 * M_PI;
  return ae;
}

}  // namespace gf::gnss
