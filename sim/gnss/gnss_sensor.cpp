#include "sim/gnss/gnss_sensor.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "estimator/gnss/nominal_constellation.hpp"
#include "estimator/gnss/rinex_nav.hpp"
#include "sim/world/rng_streams.hpp"

namespace gf::sim {
namespace {

constexpr std::uint64_t kGnssStream = 32;  // RngStream value of the receiver (not in the enum)

}  // namespace

bool readGeodeticOrigin(const mjModel* m, GnssSimConfig& cfg) {
  for (int i = 0; i < m->nnumeric; ++i) {
    if (std::string(m->names + m->name_numericadr[i]) != "geodetic_origin") continue;
    if (m->numeric_size[i] != 3)
      throw std::runtime_error("gnss: custom numeric 'geodetic_origin' needs 3 values (lat_deg lon_deg height_m)");
    const mjtNum* v = m->numeric_data + m->numeric_adr[i];
    if (!(std::abs(v[0]) <= 90 && std::abs(v[1]) <= 180 && std::abs(v[2]) < 1e5))
      throw std::runtime_error("gnss: geodetic_origin out of range (lat_deg lon_deg height_m)");
    cfg.origin_lat_deg = v[0];
    cfg.origin_lon_deg = v[1];
    cfg.origin_height_m = v[2];
    return true;
  }
  return false;
}

gnss::NavData loadConstellation(const GnssSimConfig& cfg, double duration_s) {
  if (cfg.constellation == "nominal") {
    if (!(cfg.start_gps_s > 0)) throw std::runtime_error("gnss: a nominal constellation needs start_gps_s");
    gnss::NominalConstellationOptions o;
    o.start_gps_s = cfg.start_gps_s - 7200;
    o.span_s = duration_s + 4 * 7200;
    return gnss::nominalConstellation(o);
  }
  if (cfg.constellation != "broadcast")
    throw std::runtime_error("gnss: constellation must be 'broadcast' or 'nominal', got '" + cfg.constellation + "'");
  if (cfg.nav_path.empty()) throw std::runtime_error("gnss: nav_path is empty");
  return gnss::readRinexNav(cfg.nav_path);
}

GnssSensor::GnssSensor(const mjModel* m, const GnssSimConfig& cfg, int robot_body,
                       double duration_s, std::uint64_t seed)
    : cfg_(cfg) {
  readGeodeticOrigin(m, cfg_);
  site_ = mj_name2id(m, mjOBJ_SITE, "gnss");
  if (site_ < 0) throw std::runtime_error("gnss: the robot has no site named 'gnss' (antenna)");
  receiver_ = std::make_unique<GnssReceiver>(cfg_, loadConstellation(cfg_, duration_s),
                                             streamSeed(seed, static_cast<RngStream>(kGnssStream)));
  rays_ = std::make_unique<SkyRayCaster>(m, robot_body, cfg_.nlos_prefixes);
  if (cfg_.truth_log) {
    GnssTruthLog& log = *cfg_.truth_log;
    log.origin_lat_deg = cfg_.origin_lat_deg;
    log.origin_lon_deg = cfg_.origin_lon_deg;
    log.origin_height_m = cfg_.origin_height_m;
    log.approx_pos_ecef_m = receiver_->originEcef();
    log.rate_hz = cfg_.rate_hz;
    log.epochs.clear();
  }
}

bool GnssSensor::sample(const mjModel* m, const mjData* d, TimeNs t, GnssEpoch& out) {
  const TimeNs due = toNs(static_cast<double>(next_epoch_) / cfg_.rate_hz);
  if (t < due) return false;
  while (toNs(static_cast<double>(next_epoch_) / cfg_.rate_hz) <= t) ++next_epoch_;
  const Eigen::Vector3d p_w(d->site_xpos[3 * site_], d->site_xpos[3 * site_ + 1],
                            d->site_xpos[3 * site_ + 2]);
  mjtNum vel[6];
  mj_objectVelocity(m, d, mjOBJ_SITE, site_, vel, 0);  // [angular; linear], world frame
  const Eigen::Vector3d v_w(vel[3], vel[4], vel[5]);
  SkyFn sky = [&](const Eigen::Vector3d& dir) {
    const auto t0 = std::chrono::steady_clock::now();
    const SkyRay r = rays_->cast(m, d, p_w, dir);
    ray_time_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++ray_count_;
    return r;
  };
  GnssEpochTruth truth;
  out = receiver_->observe(t, p_w, v_w, sky, cfg_.truth_log ? &truth : nullptr);
  if (cfg_.truth_log) {
    cfg_.truth_log->epochs.push_back(std::move(truth));
    cfg_.truth_log->nav = receiver_->usedNav();
  }
  return true;
}

}  // namespace gf::sim
