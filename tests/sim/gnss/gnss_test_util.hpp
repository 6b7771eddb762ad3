// Shared helpers of the GNSS simulation tests.
#pragma once

#include <string>

#include "estimator/gnss/rinex_nav.hpp"
#include "sim/gnss/gnss_receiver.hpp"
#include "sim/sim_config.hpp"

namespace gf::sim::test {

inline std::string gnssAsset(const std::string& rel) {
  return std::string(GF_TEST_DATA_DIR) + "/assets/" + rel;
}

inline const gnss::NavData& elkoNav() {
  static const gnss::NavData nav =
      gnss::readRinexNav(gnssAsset("gnss/ELKO00USA_R_20182100000_01D_MN.rnx"));
  return nav;
}

/// 2018-07-29 12:00:00 GPST (inside the ELKO file).
constexpr double kElkoNoonGps = 1216900800.0;

/// A receiver config with every random term off (noise, clock walk, ISB, C/N0 jitter).
inline GnssSimConfig noiseFreeGnss() {
  GnssSimConfig g;
  g.enabled = true;
  g.pr_sigma0_m = 0;
  g.dopp_sigma0_mps = 0;
  g.cn0_noise_db = 0;
  g.clock_h0 = g.clock_hm2 = 0;
  g.isb_sigma_s = 0;
  g.multipath_sigma0_m = 0;
  return g;
}

}  // namespace gf::sim::test
