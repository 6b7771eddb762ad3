// Scenario GNSS faults added with the receiver: gnss_outage / gnss_few_satellites (aliases of
// gnss_blockage / gnss_few_sats), gnss_multipath, gnss_noise.
#include <gtest/gtest.h>

#include "sim/faults/fault_params.hpp"
#include "sim/faults/gnss_faults.hpp"

namespace gf::sim {
namespace {

GnssEpoch epoch(TimeNs t) {
  GnssEpoch e;
  e.t_ns = t;
  for (int prn = 1; prn <= 6; ++prn) {
    GnssObservation o;
    o.prn = prn;
    o.pseudorange_m = 2.0e7 + prn;
    o.doppler_hz = 100.0 * prn;
    o.cn0_dbhz = 30.0 + prn;  // PRN 1 weakest
    e.obs.push_back(o);
  }
  return e;
}

TEST(GnssScenarioFaults, AliasesBehaveLikeTheOriginals) {
  GnssEpoch e = epoch(1500000000);
  EXPECT_FALSE(applyGnssFaults({{"gnss_outage", 1, 2, {}}}, e));
  EXPECT_TRUE(applyGnssFaults({{"gnss_outage", 2, 3, {}}}, e));
  applyGnssFaults({{"gnss_few_satellites", 1, 2, {{"count", 4}}}}, e);
  EXPECT_EQ(e.obs.size(), 4u);
  for (const auto& o : e.obs) EXPECT_GE(o.prn, 3);
}

TEST(GnssScenarioFaults, MultipathDelaysTheChosenSatelliteOnly) {
  GnssEpoch e = epoch(0), ref = epoch(0);
  applyGnssFaults({{"gnss_multipath", 0, 1, {{"prn", 4}, {"delay_m", 25}}}}, e);
  for (std::size_t k = 0; k < e.obs.size(); ++k) {
    const double d = e.obs[k].pseudorange_m - ref.obs[k].pseudorange_m;
    EXPECT_NEAR(d, e.obs[k].prn == 4 ? 25.0 : 0.0, 1e-6);
    EXPECT_NEAR(ref.obs[k].cn0_dbhz - e.obs[k].cn0_dbhz, e.obs[k].prn == 4 ? 3.0 : 0.0, 1e-9);
  }
  GnssEpoch w = epoch(0);
  applyGnssFaults({{"gnss_multipath", 0, 1, {{"count", 2}}}}, w);
  int delayed = 0;
  for (const auto& o : w.obs) delayed += o.pseudorange_m - (2.0e7 + o.prn) > 1.0 ? o.prn : 0;
  EXPECT_EQ(delayed, 1 + 2);  // the two weakest: PRN 1 and 2
}

TEST(GnssScenarioFaults, NoiseIsDeterministicAndHasTheRequestedSize) {
  const std::vector<FaultSpec> f = {{"gnss_noise", 0, 1000, {{"sigma_m", 3}, {"dopp_sigma_hz", 2}}}};
  double s2 = 0, d2 = 0;
  int n = 0;
  for (int k = 0; k < 200; ++k) {
    GnssEpoch a = epoch(k * 1000000000LL), b = epoch(k * 1000000000LL), ref = epoch(k * 1000000000LL);
    applyGnssFaults(f, a);
    applyGnssFaults(f, b);
    for (std::size_t i = 0; i < a.obs.size(); ++i, ++n) {
      EXPECT_EQ(a.obs[i].pseudorange_m, b.obs[i].pseudorange_m);
      const double dp = a.obs[i].pseudorange_m - ref.obs[i].pseudorange_m;
      const double dd = a.obs[i].doppler_hz - ref.obs[i].doppler_hz;
      s2 += dp * dp;
      d2 += dd * dd;
    }
  }
  EXPECT_NEAR(std::sqrt(s2 / n), 3.0, 0.3);
  EXPECT_NEAR(std::sqrt(d2 / n), 2.0, 0.2);
}

TEST(GnssScenarioFaults, ParametersAreValidated) {
  EXPECT_NO_THROW(validateFault({"gnss_multipath", 0, 1, {{"prn", 3}, {"sys", 1}, {"delay_m", 10}}}));
  EXPECT_THROW(validateFault({"gnss_noise", 0, 1, {{"delay_m", 10}}}), std::runtime_error);
  EXPECT_THROW(validateFault({"gnss_outage", 0, 1, {{"count", 1}}}), std::runtime_error);
}

}  // namespace
}  // namespace gf::sim
