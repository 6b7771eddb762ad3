// The `sensors.gnss` section of a scenario (simulated receiver, sim/gnss/gnss_sim_config.hpp).
#include <cstdio>

#include "estimator/gnss/gnss_time.hpp"
#include "scenarios/core/data_paths.hpp"
#include "scenarios/core/scenario_parse.hpp"
#include "sim/gnss/gnss_truth.hpp"

namespace gf::detail {
namespace {

// "YYYY-MM-DD HH:MM:SS" (GPS time) -> GPS seconds.
double parseGpsCalendar(StrictMap& m, const std::string& key, const std::string& text) {
  gnss::CalendarTime c;
  double sec = 0;
  if (std::sscanf(text.c_str(), "%d-%d-%d %d:%d:%lf", &c.year, &c.month, &c.day, &c.hour,
                  &c.minute, &sec) != 6 || c.year < 1980 || c.month < 1 || c.month > 12 ||
      c.day < 1 || c.day > 31 || c.hour > 23 || c.minute > 59 || sec < 0 || sec >= 60)
    m.fail(m.node()[key], "key '" + m.keyPath(key) + "': expected \"YYYY-MM-DD HH:MM:SS\" (GPS time)");
  c.second = sec;
  return gnss::calendarToGpsSeconds(c);
}

void parseOrigin(StrictMap o, sim::GnssSimConfig& g) {
  o.getInRange("lat_deg", g.origin_lat_deg, -90, 90);
  o.getInRange("lon_deg", g.origin_lon_deg, -180, 180);
  o.getInRange("height_m", g.origin_height_m, -1000, 1e4);
  o.finish();
}


}  // namespace

void parseGnss(StrictMap m, sim::GnssSimConfig& g) {
  m.get("enabled", g.enabled);
  m.getInRange("rate_hz", g.rate_hz, 0.1, 20);
  m.get("constellation", g.constellation);
  if (g.constellation != "broadcast" && g.constellation != "nominal")
    m.fail(m.node()["constellation"], "key '" + m.keyPath("constellation") + "': expected broadcast or nominal");
  std::string nav = "gnss/ELKO00USA_R_20182100000_01D_MN.rnx";
  m.get("nav", nav);
  std::string start;
  if (m.get("start_time", start)) g.start_gps_s = parseGpsCalendar(m, "start_time", start);
  m.getStrings("systems", g.systems);
  m.getStrings("nlos_prefixes", g.nlos_prefixes);
  m.getInRange("elevation_mask_deg", g.elevation_mask_deg, 0, 89);
  m.getInRange("pr_sigma0_m", g.pr_sigma0_m, 0, 100);
  m.getInRange("dopp_sigma0_mps", g.dopp_sigma0_mps, 0, 100);
  m.getInRange("cn0_zenith_dbhz", g.cn0_zenith_dbhz, 10, 60);
  m.getInRange("cn0_min_dbhz", g.cn0_min_dbhz, 0, 60);
  m.getInRange("nlos_attenuation_db", g.nlos_attenuation_db, 0, 60);
  m.getInRange("nlos_delay_mean_m", g.nlos_delay_mean_m, 0, 1000);
  m.getInRange("nlos_delay_min_m", g.nlos_delay_min_m, 0, 1000);
  m.getInRange("iono_scale", g.iono_scale, 0, 10);
  m.getInRange("multipath_sigma0_m", g.multipath_sigma0_m, 0, 100);
  m.getInRange("multipath_corr_dist_m", g.multipath_corr_dist_m, 1e-3, 1000);
  m.getInRange("multipath_static_tau_s", g.multipath_static_tau_s, 1e-3, 1e6);
  if (m.has("origin")) parseOrigin(m.child("origin"), g);
  m.finish();
  if (g.constellation == "nominal" && !(g.start_gps_s > 0))
    m.fail(m.node(), "key '" + m.keyPath("start_time") + "': a nominal constellation needs a start_time");
  if (g.enabled) {
    g.nav_path = nav.empty() || nav[0] == '/' ? nav : assetPath(nav);
    g.truth_log = std::make_shared<sim::GnssTruthLog>();
  }
}

}  // namespace gf::detail
