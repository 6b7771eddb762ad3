#include "estimator/gnss/gnss_epoch_csv.hpp"

#include "estimator/gnss/ephemeris.hpp"
#include "estimator/io/dataset_format.hpp"

namespace gf::gnss {

using dataset::formatDouble;

void writeGnssEpochRows(std::ostream& out, const GnssEpoch& e) {
  const std::string head = std::to_string(e.t_ns) + ',' + formatDouble(e.gps_time_s) + ',';
  if (e.obs.empty()) {
    out << head << "-,0,0,0,0,0,0,0,0\n";
    return;
  }
  for (const GnssObservation& o : e.obs) {
    out << head << systemLetter(o.sys) << ',' << o.prn << ',' << formatDouble(o.pseudorange_m)
        << ',' << formatDouble(o.doppler_hz) << ',' << formatDouble(o.cn0_dbhz) << ','
        << formatDouble(o.pr_std_m) << ',' << formatDouble(o.dopp_std_hz) << ',' << o.lock_count
        << ',' << formatDouble(o.frequency_hz) << '\n';
  }
}

std::vector<GnssEpoch> readGnssEpochsCsv(const std::string& path, const std::string& label) {
  dataset::CsvReader csv(path, label, kGnssEpochsHeader);
  std::vector<GnssEpoch> out;
  bool empty_epoch = false;  // the last epoch was written as an empty-epoch row
  while (csv.next()) {
    const TimeNs t = csv.int64At(0);
    const double gps = csv.doubleAt(1);
    const std::string& sys = csv.stringAt(2);
    if (out.empty() || t != out.back().t_ns) {
      if (!out.empty() && t < out.back().t_ns)
        csv.fail("field 't_ns': expected a time at or after the previous row's " +
                 std::to_string(out.back().t_ns));
      out.push_back({t, gps, {}});
      empty_epoch = false;
    } else if (empty_epoch || sys == "-") {
      csv.fail("an epoch without observations (sys '-') must be its only row");
    }
    if (gps != out.back().gps_time_s) csv.fail("field 'gps_time_s': differs within one epoch");
    if (sys == "-") {
      empty_epoch = true;
      continue;
    }
    GnssObservation o;
    try {
      if (sys.size() != 1) throw std::invalid_argument("length");
      o.sys = systemFromLetter(sys[0]);
    } catch (const std::invalid_argument&) {
      csv.fail("field 'sys': expected G, E, C, R, J or '-', got '" + sys + "'");
    }
    o.prn = static_cast<int>(csv.int64At(3));
    o.pseudorange_m = csv.doubleAt(4);
    o.doppler_hz = csv.doubleAt(5);
    o.cn0_dbhz = csv.doubleAt(6);
    o.pr_std_m = csv.doubleAt(7);
    o.dopp_std_hz = csv.doubleAt(8);
    o.lock_count = static_cast<int>(csv.int64At(9));
    o.frequency_hz = csv.doubleAt(10);
    out.back().obs.push_back(o);
  }
  return out;
}

}  // namespace gf::gnss
