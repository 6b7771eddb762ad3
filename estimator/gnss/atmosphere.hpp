// Atmospheric delay models for single-frequency positioning: the GPS broadcast (Klobuchar)
// ionosphere (IS-GPS-200 20.3.3.5.2.5) and the Saastamoinen troposphere with a standard
// atmosphere and a simple elevation mapping function.
#pragma once

#include "estimator/gnss/ephemeris.hpp"

namespace gf::gnss {

constexpr double kFreqL1Hz = 1575.42e6;

/// Klobuchar L1 ionospheric group delay (s) for a receiver at geodetic lat/lon (rad), a
/// satellite at azimuth/elevation (rad), at GPS time of week `tow_s`. Scale by
/// (kFreqL1Hz / f)^2 for another frequency.
double klobucharDelayS(const KlobucharParams& p, double lat_rad, double lon_rad, double az_rad,
                       double el_rad, double tow_s);

/// Standard atmosphere at a height above the geoid/ellipsoid (m).
struct StandardAtmosphere {
  double pressure_hpa = 1013.25;
  double temperature_k = 288.15;
  double water_vapour_hpa = 0.0;  // partial pressure of water vapour, hPa
};
StandardAtmosphere standardAtmosphere(double height_m, double relative_humidity);

/// Saastamoinen zenith delays (m).
struct ZenithDelay {
  double hydrostatic_m = 0.0;
  double wet_m = 0.0;
};
ZenithDelay saastamoinenZenith(const StandardAtmosphere& atm, double lat_rad, double height_m);

/// Simple mapping function 1.001 / sqrt(0.002001 + sin^2(el)) (Black & Eisner form).
double troposphereMapping(double el_rad);

/// Slant tropospheric delay (m) for a receiver at lat (rad) and ellipsoidal height (m); 0 for
/// heights outside [-100 m, 10 km] or elevations <= 0.
double troposphereDelayM(double lat_rad, double height_m, double el_rad, double relative_humidity = 0.7);

}  // namespace gf::gnss
