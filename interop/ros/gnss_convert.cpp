#include "interop/ros/gnss_convert.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "estimator/gnss/gnss_time.hpp"

namespace gf::ros_interop {
namespace {

constexpr unsigned kGps = 32, kGlo = 27, kGal = 38, kBds = 63;  // gnss_comm satellite counts

}  // namespace

unsigned satNumber(GnssSystem sys, int prn) {
  const auto in = [prn](unsigned n) { return prn >= 1 && unsigned(prn) <= n; };
  switch (sys) {
    case GnssSystem::GPS: return in(kGps) ? unsigned(prn) : 0;
    case GnssSystem::GLONASS: return in(kGlo) ? kGps + unsigned(prn) : 0;
    case GnssSystem::Galileo: return in(kGal) ? kGps + kGlo + unsigned(prn) : 0;
    case GnssSystem::BeiDou: return in(kBds) ? kGps + kGlo + kGal + unsigned(prn) : 0;
    case GnssSystem::QZSS: return 0;
  }
  return 0;
}

void satFromNumber(unsigned sat, GnssSystem& sys, int& prn) {
  if (sat == 0 || sat > kGps + kGlo + kGal + kBds)
    throw std::invalid_argument("gnss_comm satellite number " + std::to_string(sat) + " is out of range 1..160");
  if (sat <= kGps) {
    sys = GnssSystem::GPS, prn = int(sat);
  } else if (sat <= kGps + kGlo) {
    sys = GnssSystem::GLONASS, prn = int(sat - kGps);
  } else if (sat <= kGps + kGlo + kGal) {
    sys = GnssSystem::Galileo, prn = int(sat - kGps - kGlo);
  } else {
    sys = GnssSystem::BeiDou, prn = int(sat - kGps - kGlo - kGal);
  }
}

gnss_comm::GnssTimeMsg toGnssTime(double gps_s) {
  const gnss::WeekTow wt = gnss::toWeekTow(gps_s);
  gnss_comm::GnssTimeMsg t;
  t.week = static_cast<std::uint32_t>(wt.week);
  t.tow = wt.tow_s;
  return t;
}

double fromGnssTime(const gnss_comm::GnssTimeMsg& t) { return gnss::fromWeekTow(int(t.week), t.tow); }

gnss_comm::GnssMeasMsg toGnssMeasMsg(const GnssEpoch& e) {
  gnss_comm::GnssMeasMsg m;
  for (const GnssObservation& o : e.obs) {
    const unsigned sat = satNumber(o.sys, o.prn);
    if (sat == 0) continue;
    gnss_comm::GnssObsMsg ob;
    ob.time = toGnssTime(e.gps_time_s);
    ob.sat = sat;
    ob.freqs = {o.frequency_hz};
    ob.CN0 = {o.cn0_dbhz};
    ob.LLI = {0};
    ob.code = {1};  // CODE_L1C (C/A); BeiDou B1I is CODE_L2I in RTKLIB numbering
    if (o.sys == GnssSystem::BeiDou) ob.code = {40};
    ob.psr = {o.pseudorange_m};
    ob.psr_std = {o.pr_std_m};
    ob.cp = {0.0};  // no carrier phase in our observations
    ob.cp_std = {0.0};
    ob.dopp = {o.doppler_hz};
    ob.dopp_std = {o.dopp_std_hz};
    ob.status = {1};  // bit 0: pseudorange valid
    m.meas.push_back(std::move(ob));
  }
  return m;
}

GnssEpoch fromGnssMeasMsg(const gnss_comm::GnssMeasMsg& m, TimeNs t_ns) {
  GnssEpoch e;
  e.t_ns = t_ns;
  for (const gnss_comm::GnssObsMsg& ob : m.meas) {
    if (ob.psr.empty() || ob.freqs.empty()) continue;
    e.gps_time_s = fromGnssTime(ob.time);
    GnssObservation o;
    satFromNumber(ob.sat, o.sys, o.prn);
    o.pseudorange_m = ob.psr[0];
    o.frequency_hz = ob.freqs[0];
    o.doppler_hz = ob.dopp.empty() ? 0.0 : ob.dopp[0];
    o.cn0_dbhz = ob.CN0.empty() ? 0.0 : ob.CN0[0];
    o.pr_std_m = ob.psr_std.empty() ? 0.0 : ob.psr_std[0];
    o.dopp_std_hz = ob.dopp_std.empty() ? 0.0 : ob.dopp_std[0];
    e.obs.push_back(o);
  }
  return e;
}

gnss_comm::GnssEphemMsg toEphemMsg(const gnss::KeplerEphemeris& e) {
  gnss_comm::GnssEphemMsg m;
  m.sat = satNumber(e.sys, e.prn);
  if (m.sat == 0) throw std::invalid_argument("ephemeris of a satellite gnss_comm cannot number (QZSS?)");
  m.toe = toGnssTime(e.toe_s);
  m.toc = toGnssTime(e.toc_s);
  m.ttr = m.toe;
  m.ttr.tow = e.tot_sow;
  m.toe_tow = e.toe_sow;
  m.week = static_cast<std::uint32_t>(e.week);
  m.iode = static_cast<std::uint32_t>(e.iode);
  m.iodc = static_cast<std::uint32_t>(e.iodc);
  m.health = static_cast<std::uint32_t>(e.health);
  m.code = static_cast<std::uint32_t>(e.codes);
  m.ura = e.accuracy_m;
  m.A = e.sqrt_a * e.sqrt_a;
  m.e = e.e, m.i0 = e.i0, m.omg = e.omega, m.OMG0 = e.omega0, m.M0 = e.m0;
  m.delta_n = e.delta_n, m.OMG_dot = e.omega_dot, m.i_dot = e.idot;
  m.cuc = e.cuc, m.cus = e.cus, m.crc = e.crc, m.crs = e.crs, m.cic = e.cic, m.cis = e.cis;
  m.af0 = e.af0, m.af1 = e.af1, m.af2 = e.af2;
  m.tgd0 = e.tgd_s, m.tgd1 = e.tgd2_s;
  m.A_dot = 0.0, m.n_dot = 0.0;  // CNAV only
  return m;
}

gnss::KeplerEphemeris fromEphemMsg(const gnss_comm::GnssEphemMsg& m) {
  gnss::KeplerEphemeris e;
  satFromNumber(m.sat, e.sys, e.prn);
  if (e.sys == GnssSystem::GLONASS) throw std::invalid_argument("GnssEphemMsg for a GLONASS satellite");
  e.toe_s = fromGnssTime(m.toe);
  e.toc_s = fromGnssTime(m.toc);
  e.tot_sow = m.ttr.tow;
  e.toe_sow = m.toe_tow;
  e.week = int(m.week);
  e.iode = int(m.iode), e.iodc = int(m.iodc), e.health = int(m.health);
  e.codes = double(m.code);
  e.accuracy_m = m.ura;
  e.sqrt_a = std::sqrt(m.A);
  e.e = m.e, e.i0 = m.i0, e.omega = m.omg, e.omega0 = m.OMG0, e.m0 = m.M0;
  e.delta_n = m.delta_n, e.omega_dot = m.OMG_dot, e.idot = m.i_dot;
  e.cuc = m.cuc, e.cus = m.cus, e.crc = m.crc, e.crs = m.crs, e.cic = m.cic, e.cis = m.cis;
  e.af0 = m.af0, e.af1 = m.af1, e.af2 = m.af2;
  e.tgd_s = m.tgd0, e.tgd2_s = m.tgd1;
  return e;
}

gnss_comm::GnssGloEphemMsg toGloEphemMsg(const gnss::GlonassEphemeris& e) {
  gnss_comm::GnssGloEphemMsg m;
  m.sat = satNumber(GnssSystem::GLONASS, e.prn);
  if (m.sat == 0) throw std::invalid_argument("GLONASS slot " + std::to_string(e.prn) + " has no gnss_comm number");
  m.toe = toGnssTime(e.toe_s);
  m.ttr = m.toe;
  m.ttr.tow = e.msg_frame_time_s;
  m.freqo = e.freq_num;
  m.iode = 0;
  m.health = static_cast<std::uint32_t>(e.health);
  m.age = static_cast<std::uint32_t>(std::lround(e.age_days));
  m.ura = 0.0;
  m.pos_x = e.pos_m.x(), m.pos_y = e.pos_m.y(), m.pos_z = e.pos_m.z();
  m.vel_x = e.vel_mps.x(), m.vel_y = e.vel_mps.y(), m.vel_z = e.vel_mps.z();
  m.acc_x = e.acc_mps2.x(), m.acc_y = e.acc_mps2.y(), m.acc_z = e.acc_mps2.z();
  m.tau_n = -e.tau_n_s;  // RINEX stores -TauN; gnss_comm (like RTKLIB) TauN
  m.gamma = e.gamma_n;
  m.delta_tau_n = 0.0;
  return m;
}

gnss::GlonassEphemeris fromGloEphemMsg(const gnss_comm::GnssGloEphemMsg& m) {
  gnss::GlonassEphemeris e;
  GnssSystem sys;
  satFromNumber(m.sat, sys, e.prn);
  if (sys != GnssSystem::GLONASS) throw std::invalid_argument("GnssGloEphemMsg for a non-GLONASS satellite");
  e.toe_s = fromGnssTime(m.toe);
  e.msg_frame_time_s = m.ttr.tow;
  e.freq_num = m.freqo;
  e.health = int(m.health);
  e.age_days = double(m.age);
  e.pos_m = {m.pos_x, m.pos_y, m.pos_z};
  e.vel_mps = {m.vel_x, m.vel_y, m.vel_z};
  e.acc_mps2 = {m.acc_x, m.acc_y, m.acc_z};
  e.tau_n_s = -m.tau_n;
  e.gamma_n = m.gamma;
  return e;
}

gnss_comm::StampedFloat64Array toIonoMsg(const gnss::KlobucharParams& k, const ros::Time& stamp) {
  gnss_comm::StampedFloat64Array m;
  m.header.stamp = stamp;
  m.data.assign(k.alpha.begin(), k.alpha.end());
  m.data.insert(m.data.end(), k.beta.begin(), k.beta.end());
  return m;
}

gnss::KlobucharParams fromIonoMsg(const gnss_comm::StampedFloat64Array& m) {
  if (m.data.size() != 8)
    throw std::invalid_argument("iono parameters: expected 8 numbers, got " + std::to_string(m.data.size()));
  gnss::KlobucharParams k;
  for (int i = 0; i < 4; ++i) k.alpha[i] = m.data[i], k.beta[i] = m.data[4 + i];
  k.valid = true;
  return k;
}

void recomputeLockCounts(std::vector<GnssEpoch>& epochs) {
  std::map<unsigned, int> run;  // sat number -> consecutive epochs so far
  for (GnssEpoch& e : epochs) {
    std::map<unsigned, int> next;
    for (GnssObservation& o : e.obs) {
      const unsigned key = unsigned(o.sys) * 1000u + unsigned(o.prn);
      o.lock_count = (run.count(key) ? run[key] : 0) + 1;
      next[key] = o.lock_count;
    }
    run.swap(next);
  }
}

}  // namespace gf::ros_interop
