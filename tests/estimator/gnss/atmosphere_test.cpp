#include <cmath>

#include <gtest/gtest.h>

#include "estimator/gnss/atmosphere.hpp"

namespace gf::gnss {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The coefficients of the SEPT078M.21P header (2021-03-19).
KlobucharParams septParams() {
  KlobucharParams p;
  p.alpha = {0.1118e-07, 0.7451e-08, -0.5960e-07, -0.5960e-07};
  p.beta = {0.9011e+05, 0.0, -0.1966e+06, -0.6554e+05};
  p.valid = true;
  return p;
}

TEST(Klobuchar, NightFloorIsFiveNanosecondsAtZenith) {
  // Local time ~ 02:00 at lon 0 (tow within a day = 7200 s): cosine term off, delay = F * 5 ns.
  const double d = klobucharDelayS(septParams(), 0.0, 0.0, 0.0, 90 * kDeg, 7200.0);
  const double f_zenith = 1.0 + 16.0 * std::pow(0.53 - 0.5, 3);
  EXPECT_NEAR(d, f_zenith * 5e-9, 1e-15);
  EXPECT_NEAR(d * 299792458.0, 1.50, 0.01);  // ~1.5 m
}

TEST(Klobuchar, DaytimePeakAndShape) {
  const KlobucharParams p = septParams();
  const double lat = 35.34 * kDeg, lon = 139.52 * kDeg;
  // Local 14:00 at the pierce point is the peak: tow such that 4.32e4*lam_i + tow = 50400.
  const double tow_peak = std::fmod(50400.0 - 4.32e4 * (139.52 / 180.0) + 86400.0, 86400.0);
  const double peak = klobucharDelayS(p, lat, lon, 0.0, 90 * kDeg, tow_peak);
  const double before = klobucharDelayS(p, lat, lon, 0.0, 90 * kDeg, tow_peak - 3 * 3600.0);
  const double night = klobucharDelayS(p, lat, lon, 0.0, 90 * kDeg, tow_peak + 12 * 3600.0);
  EXPECT_GT(peak, before);
  EXPECT_GT(before, night);
  // Worked value, zenith at the peak: psi = 0.0137/0.61 - 0.022 = 0.000459 semicircles,
  // phi_m = phi_i + 0.064 cos((lam_i - 1.617) pi), AMP = poly(alpha, phi_m), F = 1.000432.
  const double phi_i = 35.34 / 180.0 + 0.0137 / 0.61 - 0.022;
  const double phi_m = phi_i + 0.064 * std::cos((139.52 / 180.0 - 1.617) * M_PI);
  const double amp = p.alpha[0] + phi_m * (p.alpha[1] + phi_m * (p.alpha[2] + phi_m * p.alpha[3]));
  const double expected = (1.0 + 16.0 * std::pow(0.03, 3)) * (5e-9 + amp);
  EXPECT_NEAR(peak * 299792458.0, expected * 299792458.0, 0.03);  // within 3 cm
  EXPECT_GT(peak * 299792458.0, 2.0);
  EXPECT_LT(peak * 299792458.0, 10.0);
  // Low elevations see a longer slant path: F(5 deg) ~ 2.7 F(90 deg).
  const double low = klobucharDelayS(p, lat, lon, 0.0, 5 * kDeg, tow_peak);
  EXPECT_GT(low / peak, 2.0);
  EXPECT_EQ(klobucharDelayS(p, lat, lon, 0.0, -1 * kDeg, tow_peak), 0.0);
}

TEST(Troposphere, SaastamoinenZenithAtSeaLevel) {
  const StandardAtmosphere atm = standardAtmosphere(0.0, 0.0);
  EXPECT_NEAR(atm.pressure_hpa, 1013.25, 1e-9);
  EXPECT_NEAR(atm.temperature_k, 288.15, 1e-9);
  const ZenithDelay z = saastamoinenZenith(atm, 45 * kDeg, 0.0);
  EXPECT_NEAR(z.hydrostatic_m, 2.3069, 0.001);  // 0.0022768 * 1013.25
  EXPECT_EQ(z.wet_m, 0.0);
  const ZenithDelay wet = saastamoinenZenith(standardAtmosphere(0.0, 0.7), 45 * kDeg, 0.0);
  EXPECT_NEAR(wet.wet_m, 0.12, 0.02);  // ~12 cm at 15 C, 70 % humidity
  const double zenith = troposphereDelayM(45 * kDeg, 0.0, 90 * kDeg, 0.7);
  EXPECT_NEAR(zenith, 2.43, 0.03);
  // Higher sites see less atmosphere; low elevations more (~10x at 5 deg).
  EXPECT_LT(troposphereDelayM(45 * kDeg, 2000.0, 90 * kDeg), 0.8 * zenith);
  EXPECT_NEAR(troposphereDelayM(45 * kDeg, 0.0, 5 * kDeg, 0.7) / zenith, 10.2, 0.5);
  EXPECT_NEAR(troposphereMapping(90 * kDeg), 1.0, 1e-6);
}

}  // namespace
}  // namespace gf::gnss
