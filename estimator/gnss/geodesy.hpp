// WGS-84 coordinate conversions (GeographicLib): ECEF <-> geodetic <-> local ENU, and the
// azimuth/elevation of a satellite seen from a receiver.
#pragma once

#include <Eigen/Core>

namespace gf::gnss {

/// Geodetic coordinates on the WGS-84 ellipsoid.
struct Geodetic {
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double height_m = 0.0;  // ellipsoidal height, m
};

Geodetic ecefToGeodetic(const Eigen::Vector3d& p_ecef_m);
Eigen::Vector3d geodeticToEcef(const Geodetic& g);

/// Rotation R_enu_ecef (rows: east, north, up unit vectors in ECEF) at lat/lon.
Eigen::Matrix3d enuFromEcefRotation(double lat_rad, double lon_rad);

/// Position p (ECEF, m) in the ENU frame centred at `origin_ecef_m` (m).
Eigen::Vector3d ecefToEnu(const Eigen::Vector3d& p_ecef_m, const Eigen::Vector3d& origin_ecef_m);
/// Inverse of ecefToEnu.
Eigen::Vector3d enuToEcef(const Eigen::Vector3d& p_enu_m, const Eigen::Vector3d& origin_ecef_m);

struct AzEl {
  double az_rad = 0.0;  // from north, clockwise (towards east), [0, 2pi)
  double el_rad = 0.0;  // above the local horizon, [-pi/2, pi/2]
};
/// Azimuth/elevation of `sat_ecef_m` seen from `rx_ecef_m` (ellipsoidal normal as up).
AzEl azimuthElevation(const Eigen::Vector3d& rx_ecef_m, const Eigen::Vector3d& sat_ecef_m);

}  // namespace gf::gnss
