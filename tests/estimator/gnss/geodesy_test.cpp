#include <cmath>

#include <gtest/gtest.h>

#include "estimator/gnss/geodesy.hpp"

namespace gf::gnss {
namespace {

TEST(Geodesy, EcefGeodeticRoundTrip) {
  const Eigen::Vector3d sept(-3962108.673, 3381309.574, 3668678.638);
  const Geodetic g = ecefToGeodetic(sept);
  // Kamakura, Japan: about 35.34 N, 139.52 E, tens of metres above the ellipsoid.
  EXPECT_NEAR(g.lat_rad * 180 / M_PI, 35.339, 0.01);
  EXPECT_NEAR(g.lon_rad * 180 / M_PI, 139.522, 0.01);
  EXPECT_NEAR(g.height_m, 65.0, 30.0);
  EXPECT_LT((geodeticToEcef(g) - sept).norm(), 1e-6);
  for (double lat : {-89.9, -45.0, 0.0, 30.0, 89.9})
    for (double h : {-100.0, 0.0, 20200e3}) {
      const Geodetic in{lat * M_PI / 180, 2.0, h};
      const Geodetic out = ecefToGeodetic(geodeticToEcef(in));
      EXPECT_NEAR(out.lat_rad, in.lat_rad, 1e-11);
      EXPECT_NEAR(out.lon_rad, in.lon_rad, 1e-11);
      EXPECT_NEAR(out.height_m, in.height_m, 1e-4);
    }
}

TEST(Geodesy, EquatorPointAndEnu) {
  const Eigen::Vector3d p = geodeticToEcef({0.0, 0.0, 0.0});
  EXPECT_NEAR(p.x(), 6378137.0, 1e-6);  // WGS-84 semi-major axis
  const Eigen::Vector3d up = p + Eigen::Vector3d(10, 0, 0);
  const Eigen::Vector3d enu = ecefToEnu(up, p);
  EXPECT_NEAR(enu.z(), 10.0, 1e-6);
  EXPECT_NEAR(enu.head<2>().norm(), 0.0, 1e-6);
  const Eigen::Vector3d o(-3962108.673, 3381309.574, 3668678.638);
  const Eigen::Vector3d q = o + Eigen::Vector3d(3.0, -4.0, 5.0);
  const Eigen::Vector3d e = ecefToEnu(q, o);
  EXPECT_NEAR(e.norm(), std::sqrt(50.0), 1e-6);
  EXPECT_LT((enuToEcef(e, o) - q).norm(), 1e-6);
  const Geodetic g = ecefToGeodetic(o);
  EXPECT_LT((enuFromEcefRotation(g.lat_rad, g.lon_rad) * (q - o) - e).norm(), 1e-6);
}

TEST(Geodesy, AzimuthElevation) {
  const Eigen::Vector3d rx = geodeticToEcef({0.0, 0.0, 0.0});
  const AzEl zen = azimuthElevation(rx, rx * 4.0);
  EXPECT_NEAR(zen.el_rad, M_PI / 2, 1e-9);
  const AzEl north = azimuthElevation(rx, rx + Eigen::Vector3d(0, 0, 1000));
  EXPECT_NEAR(north.el_rad, 0.0, 1e-9);
  EXPECT_NEAR(north.az_rad, 0.0, 1e-9);
  const AzEl east = azimuthElevation(rx, rx + Eigen::Vector3d(1000, 1000, 0));
  EXPECT_NEAR(east.az_rad, M_PI / 2, 1e-9);
  EXPECT_NEAR(east.el_rad, M_PI / 4, 1e-9);
}

}  // namespace
}  // namespace gf::gnss
