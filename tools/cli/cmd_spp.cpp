// groundfusion spp --obs OBS --nav NAV --out POS.csv [--mask-deg 15] [--truth-ecef X,Y,Z]:
// single-point positioning of every epoch of a RINEX observation file with broadcast
// ephemerides; one CSV row per epoch (invalid epochs: nan values and the reason in `status`).
// --systems GE restricts the constellations. With --truth-ecef, prints the horizontal / vertical
// RMS error against that position; with --truth-csv (a simulated dataset's gnss/truth.csv), against
// the true antenna position of each epoch (matched by GPS week and time of week).
#include <algorithm>
#include <cmath>
#include <map>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "estimator/gnss/geodesy.hpp"
#include "estimator/gnss/gnss_time.hpp"
#include "estimator/gnss/rinex_nav.hpp"
#include "estimator/gnss/rinex_obs.hpp"
#include "estimator/gnss/spp.hpp"
#include "estimator/gnss/spp_csv.hpp"
#include "estimator/io/atomic_file.hpp"
#include "estimator/io/dataset_format.hpp"
#include "sim/gnss/gnss_export.hpp"
#include "tools/cli/commands.hpp"

namespace gf::cli {
namespace {

struct SppArgs {
  std::string obs;
  std::vector<std::string> navs;
  std::string out;
  double mask_deg = 15.0;
  std::vector<double> truth;
  std::string truth_csv;  // gnss/truth.csv of a simulated dataset
  std::string systems = "GECJ";  // RINEX letters of the constellations to use
};

// Truth position per epoch: key = GPS seconds rounded to ms.
using TruthMap = std::map<long long, Eigen::Vector3d>;

long long timeKey(double gps_s) { return std::llround(gps_s * 1e3); }

TruthMap readTruthCsv(const std::string& path) {
  dataset::CsvReader csv(path, path, sim::kGnssTruthHeader);
  TruthMap out;
  while (csv.next())
    out[timeKey(gnss::fromWeekTow(static_cast<int>(csv.int64At(0)), csv.doubleAt(1)))] =
        Eigen::Vector3d(csv.doubleAt(2), csv.doubleAt(3), csv.doubleAt(4));
  return out;
}

// truth_at(gps_s, out) -> false when there is no truth for that epoch.
template <class TruthAt>
void printTruthStats(const std::vector<gnss::SppResult>& sols, const TruthAt& truth_at) {
  std::vector<double> h;
  double h2 = 0.0, v2 = 0.0;
  for (const auto& s : sols) {
    Eigen::Vector3d truth;
    if (!s.valid || !truth_at(s.gps_time_s, truth)) continue;
    const Eigen::Vector3d enu = gnss::ecefToEnu(s.pos_ecef_m, truth);
    h.push_back(enu.head<2>().norm());
    h2 += enu.head<2>().squaredNorm();
    v2 += enu.z() * enu.z();
  }
  if (h.empty()) return;
  const double n = static_cast<double>(h.size());
  std::sort(h.begin(), h.end());
  const double h95 = h[std::min(h.size() - 1, static_cast<std::size_t>(0.95 * n))];
  std::cout << fmt::format("vs truth: horizontal RMS {:.3f} m (95 % {:.3f} m), vertical RMS {:.3f} m over {} epochs\n",
                           std::sqrt(h2 / n), h95, std::sqrt(v2 / n), h.size());
}

int runSpp(const SppArgs& a) {
  gnss::NavData nav;
  for (const auto& p : a.navs) gnss::mergeNav(nav, gnss::readRinexNav(p));
  const gnss::ObsData obs = gnss::readRinexObs(a.obs);
  gnss::SppOptions opt;
  opt.elevation_mask_deg = a.mask_deg;
  opt.systems.clear();
  for (char c : a.systems) {
    if (c == ',' || c == '+') continue;
    if (c != 'G' && c != 'E' && c != 'C' && c != 'J')
      throw InputError("--systems: unsupported system '" + std::string(1, c) + "' (use G, E, C, J)");
    opt.systems.push_back(gnss::systemFromLetter(c));
  }
  std::vector<gnss::SppResult> sols;
  Eigen::Vector3d seed = Eigen::Vector3d::Zero();  // last valid position seeds the next epoch
  for (const auto& ep : obs.epochs) {
    sols.push_back(gnss::solveSpp(ep, nav, opt, seed.isZero() ? nullptr : &seed));
    seed = sols.back().valid ? sols.back().pos_ecef_m : Eigen::Vector3d::Zero();
  }
  writeFileAtomically(a.out, [&](std::ostream& out) {
    out << gnss::kSppCsvHeader << "\n";
    for (const auto& s : sols) out << gnss::sppCsvRow(s) << "\n";
  });
  int valid = 0;
  for (const auto& s : sols) valid += s.valid ? 1 : 0;
  std::cout << fmt::format("{}: {} of {} epochs solved -> {}\n", a.obs, valid, sols.size(), a.out);
  if (a.truth.size() == 3) {
    const Eigen::Vector3d t(a.truth[0], a.truth[1], a.truth[2]);
    printTruthStats(sols, [&](double, Eigen::Vector3d& out) { return out = t, true; });
  }
  if (!a.truth_csv.empty()) {
    const TruthMap truth = readTruthCsv(a.truth_csv);
    printTruthStats(sols, [&](double gps_s, Eigen::Vector3d& out) {
      const auto it = truth.find(timeKey(gps_s));
      if (it == truth.end()) return false;
      out = it->second;
      return true;
    });
  }
  return 0;
}

void setupSpp(CLI::App& app, int& rc) {
  auto a = std::make_shared<SppArgs>();
  CLI::App* cmd = app.add_subcommand("spp", "Single-point positioning of a RINEX observation file");
  cmd->add_option("--obs", a->obs, "RINEX 2.1x/3.0x observation file")->required();
  cmd->add_option("--nav", a->navs, "RINEX navigation file (repeatable)")->required();
  cmd->add_option("--out", a->out, "output CSV, one row per epoch")->required();
  cmd->add_option("--mask-deg", a->mask_deg, "elevation mask, deg (default 15)");
  cmd->add_option("--systems", a->systems, "constellations to use, RINEX letters (default GECJ)");
  cmd->add_option("--truth-ecef", a->truth, "known position X,Y,Z (m): print RMS errors")
      ->delimiter(',')->expected(3);
  cmd->add_option("--truth-csv", a->truth_csv,
                  "gnss/truth.csv of a simulated dataset: print RMS errors against it per epoch");
  cmd->callback([a, &rc] {
    try {
      rc = runSpp(*a);
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      rc = 2;
    }
  });
}

}  // namespace
}  // namespace gf::cli

GF_REGISTER_COMMAND(spp, gf::cli::setupSpp);
