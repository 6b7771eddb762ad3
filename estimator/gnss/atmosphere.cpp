#include "estimator/gnss/atmosphere.hpp"

#include <algorithm>
#include <cmath>

namespace gf::gnss {
namespace {

double polySemicircles(const std::array<double, 4>& c, double x) {
  return c[0] + x * (c[1] + x * (c[2] + x * c[3]));
}

}  // namespace

double klobucharDelayS(const KlobucharParams& p, double lat_rad, double lon_rad, double az_rad,
                       double el_rad, double tow_s) {
  if (el_rad <= 0.0) return 0.0;
  // The ICD algorithm works in semicircles.
  const double el = el_rad / M_PI, phi_u = lat_rad / M_PI, lam_u = lon_rad / M_PI;
  const double psi = 0.0137 / (el + 0.11) - 0.022;  // Earth-centred angle, semicircles
  const double phi_i = std::clamp(phi_u + psi * std::cos(az_rad), -0.416, 0.416);
  const double lam_i = lam_u + psi * std::sin(az_rad) / std::cos(phi_i * M_PI);
  const double phi_m = phi_i + 0.064 * std::cos((lam_i - 1.617) * M_PI);  // geomagnetic latitude
  double t = std::fmod(4.32e4 * lam_i + tow_s, 86400.0);                   // local time, s
  if (t < 0.0) t += 86400.0;
  const double f = 1.0 + 16.0 * std::pow(0.53 - el, 3);  // obliquity factor
  const double amp = std::max(0.0, polySemicircles(p.alpha, phi_m));
  const double per = std::max(72000.0, polySemicircles(p.beta, phi_m));
  const double x = 2.0 * M_PI * (t - 50400.0) / per;  // phase, rad
  if (std::abs(x) >= 1.57) return f * 5e-9;
  const double x2 = x * x;
  return f * (5e-9 + amp * (1.0 - x2 / 2.0 + x2 * x2 / 24.0));
}

StandardAtmosphere standardAtmosphere(double height_m, double relative_humidity) {
  StandardAtmosphere a;
  const double h = std::max(0.0, height_m);
  a.pressure_hpa = 1013.25 * std::pow(1.0 - 2.2557e-5 * h, 5.2568);
  a.temperature_k = 288.15 - 6.5e-3 * h;
  const double tc = a.temperature_k - 273.15;
  const double saturation_hpa = 6.1078 * std::exp(17.27 * tc / (tc + 237.3));  // Magnus-Tetens
  a.water_vapour_hpa = std::clamp(relative_humidity, 0.0, 1.0) * saturation_hpa;
  return a;
}

ZenithDelay saastamoinenZenith(const StandardAtmosphere& atm, double lat_rad, double height_m) {
  ZenithDelay z;
  const double g_factor = 1.0 - 0.00266 * std::cos(2.0 * lat_rad) - 0.00028 * height_m * 1e-3;
  z.hydrostatic_m = 0.0022768 * atm.pressure_hpa / g_factor;
  z.wet_m = 0.002277 * (1255.0 / atm.temperature_k + 0.05) * atm.water_vapour_hpa;
  return z;
}

double troposphereMapping(double el_rad) {
  const double s = std::sin(el_rad);
  return 1.001 / std::sqrt(0.002001 + s * s);
}

double troposphereDelayM(double lat_rad, double height_m, double el_rad, double relative_humidity) {
  if (el_rad <= 0.0 || height_m < -100.0 || height_m > 1e4) return 0.0;
  const ZenithDelay z = saastamoinenZenith(standardAtmosphere(height_m, relative_humidity), lat_rad, height_m);
  return (z.hydrostatic_m + z.wet_m) * troposphereMapping(el_rad);
}

}  // namespace gf::gnss
