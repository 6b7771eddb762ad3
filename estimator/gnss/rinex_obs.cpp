#include "estimator/gnss/rinex_obs.hpp"

#include <fstream>
#include <functional>

#include "estimator/gnss/ephemeris.hpp"
#include "estimator/gnss/gnss_time.hpp"

namespace gf::gnss {
namespace {

// Column indices of the chosen pseudorange, Doppler and C/N0 of one system (-1 = absent).
struct SignalIndex {
  int code = -1, doppler = -1, cn0 = -1;
};

int indexOf(const std::vector<std::string>& types, const std::string& code) {
  for (std::size_t i = 0; i < types.size(); ++i)
    if (types[i] == code) return static_cast<int>(i);
  return -1;
}

SignalIndex chooseSignals(char sys, const std::vector<std::string>& types, bool v3) {
  static const std::map<char, std::vector<std::string>> kPriority = {
      {'G', {"1C"}}, {'J', {"1C", "1X"}}, {'E', {"1C", "1X", "1B", "1Z"}},
      {'C', {"2I", "2X", "1I"}}, {'R', {"1C", "1P"}}};
  SignalIndex s;
  if (!v3) {
    for (const char* c : {"C1", "P1"})
      if ((s.code = indexOf(types, c)) >= 0) break;
    s.doppler = indexOf(types, "D1");
    s.cn0 = indexOf(types, "S1");
    return s;
  }
  const auto it = kPriority.find(sys);
  if (it == kPriority.end()) return s;
  for (const auto& ba : it->second) {
    s.code = indexOf(types, "C" + ba);
    if (s.code < 0) continue;
    s.doppler = indexOf(types, "D" + ba);
    s.cn0 = indexOf(types, "S" + ba);
    break;
  }
  return s;
}

// Where a record's continuation lines come from: the file (header) or an event's special
// records (epoch flags 2-5), which count them.
using NextLine = std::function<std::string(const char* what)>;

void readObsTypes(LineReader& r, std::string line, ObsHeader& h, bool v3, const NextLine& next) {
  const char sys = v3 ? line[0] : ' ';
  const int n = v3 ? parseInt(r, line, 3, 3) : parseInt(r, line, 0, 6);
  const int per_line = v3 ? 13 : 9;
  auto& types = h.obs_types[sys];
  types.clear();  // a list repeated after an epoch flag 4 replaces the header's
  for (int i = 0; i < n; ++i) {
    if (i > 0 && i % per_line == 0) line = next(v3 ? "SYS / # / OBS TYPES" : "# / TYPES OF OBSERV");
    const int k = i % per_line;
    std::string code = v3 ? field(line, 7 + 4 * k, 3) : field(line, 10 + 6 * k, 2);
    if (code.find(' ') != std::string::npos || code.empty()) r.fail("malformed observation type list");
    types.push_back(code);
  }
}

/// One header record, in the header or after an epoch flag 2-5 (header information that
/// follows an event applies from there on); records the reader does not use are skipped.
void applyHeaderRecord(LineReader& r, const std::string& line, ObsHeader& h, bool v3, const NextLine& next) {
  const std::string label = headerLabel(line);
  if (label == "MARKER NAME") {
    h.marker_name = field(line, 0, 60);
    while (!h.marker_name.empty() && h.marker_name.back() == ' ') h.marker_name.pop_back();
  }
  if (label == "APPROX POSITION XYZ")
    h.approx_pos_ecef_m = {parseDouble(r, line, 0, 14), parseDouble(r, line, 14, 14), parseDouble(r, line, 28, 14)};
  if (label == "INTERVAL") h.interval_s = parseDouble(r, line, 0, 10);
  if (label == "SYS / # / OBS TYPES" && v3) readObsTypes(r, line, h, true, next);
  if (label == "# / TYPES OF OBSERV" && !v3) readObsTypes(r, line, h, false, next);
  if (label == "TIME OF FIRST OBS" && !blankField(line, 48, 3)) h.time_system = field(line, 48, 3);
}

ObsHeader readHeader(LineReader& r) {
  ObsHeader h;
  std::string line = r.require("RINEX VERSION / TYPE");
  if (headerLabel(line) != "RINEX VERSION / TYPE") r.fail("first line must be RINEX VERSION / TYPE");
  h.version = parseDouble(r, line, 0, 9);
  if (h.version < 2.0 || h.version >= 4.0) r.fail("unsupported RINEX version " + field(line, 0, 9));
  if (field(line, 20, 1) != "O") r.fail("not an observation file (type '" + field(line, 20, 1) + "')");
  const bool v3 = h.version >= 3.0;
  const NextLine from_file = [&r](const char* what) { return r.require(what); };
  while (true) {
    line = r.require("END OF HEADER");
    if (headerLabel(line) == "END OF HEADER") break;
    applyHeaderRecord(r, line, h, v3, from_file);  // any order after the first line
  }
  if (h.obs_types.empty()) r.fail("header has no observation types");
  return h;
}

double epochToGps(const CalendarTime& c, const std::string& ts) {
  if (ts == "BDT") return calendarToGpsSeconds(c) - kBdtMinusGpsS;
  if (ts == "GLO") return utcToGpsSeconds(c);
  return calendarToGpsSeconds(c);
}

// Epoch header fields common to both versions. Flags (RINEX 2.11 / 3.04): 0 OK, 1 power
// failure since the previous epoch, 2 start moving antenna, 3 new site occupation, 4 header
// information follows, 5 external event, 6 cycle-slip records follow; for 2-5 n_sat counts the
// special records that follow, and the epoch fields may be blank.
struct EpochLine {
  CalendarTime t;  // unset for an event with blank epoch fields
  int flag = 0, n_sat = 0;
  std::vector<std::string> sats;  // RINEX 2 only: "G01" ...
};

EpochLine readEpochLine(LineReader& r, const std::string& line, bool v3) {
  EpochLine e;
  if (v3 && (line.empty() || line[0] != '>')) r.fail("expected an epoch line starting with '>'");
  e.flag = parseInt(r, line, v3 ? 31 : 28, 1);
  e.n_sat = parseInt(r, line, v3 ? 32 : 29, 3);
  if (e.flag < 0 || e.flag > 6) r.fail("epoch flag " + std::to_string(e.flag) + ": expected 0-6");
  if (e.flag >= 2 && e.flag <= 5 && (v3 ? blankField(line, 2, 27) : blankField(line, 1, 26))) {
    if (e.n_sat < 0) r.fail("malformed epoch line (expected a record count >= 0)");
    return e;
  }
  if (v3) {
    e.t = {parseInt(r, line, 2, 4), parseInt(r, line, 7, 2), parseInt(r, line, 10, 2),
           parseInt(r, line, 13, 2), parseInt(r, line, 16, 2), parseDouble(r, line, 18, 11)};
  } else {
    const int yy = parseInt(r, line, 1, 2);
    e.t = {yy < 80 ? 2000 + yy : 1900 + yy, parseInt(r, line, 4, 2), parseInt(r, line, 7, 2),
           parseInt(r, line, 10, 2), parseInt(r, line, 13, 2), parseDouble(r, line, 15, 11)};
  }
  // Years 1980-2200: GNSS time starts in 1980 and t_ns (int64 ns) overflows after 2272.
  if (e.t.year < 1980 || e.t.year > 2200 || e.t.month < 1 || e.t.month > 12 || e.t.day < 1 ||
      e.t.day > 31 || e.t.hour < 0 || e.t.hour > 23 || e.t.minute < 0 || e.t.minute > 59 ||
      !(e.t.second >= 0 && e.t.second < 61) || e.n_sat < 0)
    r.fail("malformed epoch line (expected year 1980-2200, month 1-12, day 1-31, hh 0-23, "
           "mm 0-59, ss 0-60, satellites >= 0)");
  if (!v3 && (e.flag <= 1 || e.flag == 6)) {  // these list their satellites
    std::string l = line;
    for (int i = 0; i < e.n_sat; ++i) {
      if (i > 0 && i % 12 == 0) l = r.require("satellite list continuation");
      std::string s = field(l, 32 + 3 * (i % 12), 3);
      if (s.size() != 3) r.fail("satellite list shorter than the satellite count");
      if (s[0] == ' ') s[0] = 'G';
      e.sats.push_back(s);
    }
  }
  return e;
}

// Reads the observation values of one satellite (v3: from one line; v2: 5 per line).
std::vector<double> readValues(LineReader& r, std::string line, std::size_t n, bool v3) {
  std::vector<double> v(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!v3 && i > 0 && i % 5 == 0) line = r.require("observation continuation line");
    const std::size_t pos = v3 ? 3 + 16 * i : 16 * (i % 5);
    v[i] = parseDouble(r, line, pos, 14, 0.0);
  }
  return v;
}

class ObsParser {
 public:
  ObsParser(LineReader& r, ObsData& d) : r_(r), d_(d), v3_(d.header.version >= 3.0) {
    for (const auto& [sys, types] : d.header.obs_types) index_[sys] = chooseSignals(sys, types, v3_);
  }

  void run() {
    std::string line;
    while (r_.next(line)) {
      if (line.find_first_not_of(' ') == std::string::npos) continue;
      const EpochLine e = readEpochLine(r_, line, v3_);
      if (e.flag >= 2 && e.flag <= 5) {
        readEventRecords(e);
        continue;
      }
      if (e.flag == 6) {  // cycle-slip records: observation layout, not observations
        for (int i = 0; i < e.n_sat; ++i) readSatellite(e, i, nullptr);
        continue;
      }
      GnssEpoch ep;
      ep.gps_time_s = epochToGps(e.t, d_.header.time_system);
      ep.t_ns = toNs(ep.gps_time_s);
      for (int i = 0; i < e.n_sat; ++i) readSatellite(e, i, &ep);
      updateLocks(ep);
      d_.epochs.push_back(std::move(ep));
    }
  }

 private:
  // The special records of an event (flags 2-5): header records apply from here on (new
  // observation types, a new site's marker), comments and other records are skipped.
  void readEventRecords(const EpochLine& e) {
    int left = e.n_sat;
    const NextLine next = [&](const char* what) {
      if (left <= 0) r_.fail(std::string("the event's record count ends inside a ") + what + " record");
      --left;
      return r_.require("event record line");
    };
    while (left > 0) applyHeaderRecord(r_, next("event"), d_.header, v3_, next);
    for (const auto& [sys, types] : d_.header.obs_types) index_[sys] = chooseSignals(sys, types, v3_);
  }

  // One satellite's observation record; ep null: read and dropped (cycle-slip records).
  void readSatellite(const EpochLine& e, int i, GnssEpoch* ep) {
    std::string line = v3_ ? r_.require("satellite observation line") : std::string();
    const std::string sat = v3_ ? field(line, 0, 3) : e.sats[i];
    if (sat.size() < 3 || std::string("GRECJSI").find(sat[0]) == std::string::npos)
      r_.fail("malformed satellite id '" + sat + "'");
    const int prn = parseInt(r_, sat, 1, 2);
    const char key = v3_ ? sat[0] : ' ';
    const auto types_it = d_.header.obs_types.find(key);
    if (types_it == d_.header.obs_types.end()) r_.fail("no observation types for system '" + sat.substr(0, 1) + "'");
    if (!v3_) line = r_.require("satellite observation line");
    const std::vector<double> v = readValues(r_, line, types_it->second.size(), v3_);
    const SignalIndex& s = index_[key];
    if (!ep || sat[0] == 'S' || sat[0] == 'I' || s.code < 0 || v[s.code] == 0.0) return;
    GnssObservation o;
    o.sys = systemFromLetter(sat[0]);
    o.prn = prn;
    o.pseudorange_m = v[s.code];
    o.doppler_hz = s.doppler >= 0 ? v[s.doppler] : 0.0;
    o.cn0_dbhz = s.cn0 >= 0 ? v[s.cn0] : 0.0;
    o.frequency_hz = signalFrequencyHz(o.sys);
    ep->obs.push_back(o);
  }

  void updateLocks(GnssEpoch& ep) {
    std::map<std::pair<int, int>, int> now;
    for (auto& o : ep.obs) {
      const std::pair<int, int> k{static_cast<int>(o.sys), o.prn};
      const auto it = locks_.find(k);
      o.lock_count = it == locks_.end() ? 1 : it->second + 1;
      now[k] = o.lock_count;
    }
    locks_ = std::move(now);
  }

  LineReader& r_;
  ObsData& d_;
  bool v3_;
  std::map<char, SignalIndex> index_;
  std::map<std::pair<int, int>, int> locks_;
};

}  // namespace

double signalFrequencyHz(GnssSystem sys) {
  switch (sys) {
    case GnssSystem::BeiDou: return 1561.098e6;
    case GnssSystem::GLONASS: return 1602.0e6;
    default: return 1575.42e6;
  }
}

ObsData readRinexObs(std::istream& in, const std::string& name) {
  rejectGzip(in, name);
  LineReader r(in, name);
  ObsData d;
  d.header = readHeader(r);
  ObsParser(r, d).run();
  return d;
}

ObsData readRinexObs(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RinexError(path + ": cannot open observation file");
  return readRinexObs(in, path);
}

}  // namespace gf::gnss
