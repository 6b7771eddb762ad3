// GNSS faults on receiver epochs through FaultInjector::applySensors: blockage drops epochs,
// few_sats keeps the strongest, nlos biases the weakest; other measurements pass unchanged.
#include <gtest/gtest.h>

#include "sim/world/fault_injector.hpp"

namespace gf::sim {
namespace {

GnssEpoch epoch(double t_s) {
  GnssEpoch e;
  e.t_ns = toNs(t_s);
  for (int k = 0; k < 8; ++k) {
    GnssObservation o;
    o.prn = k + 1;
    o.pseudorange_m = 2.0e7 + 1000.0 * k;
    o.cn0_dbhz = 30.0 + 2.0 * ((k * 5) % 8);  // distinct levels 30..44
    e.obs.push_back(o);
  }
  return e;
}

std::vector<Measurement> batch(double t_s) {
  ImuSample imu;
  imu.t_ns = toNs(t_s);
  WheelSample wheel;
  wheel.t_ns = toNs(t_s);
  wheel.v_mps = 0.1;
  return {imu, epoch(t_s), wheel};
}

TEST(GnssFaults, BlockageDropsEpochsOnlyInsideWindow) {
  FaultInjector f({{"gnss_blockage", 1.0, 2.0, {}}});
  auto in = batch(1.5), out = batch(2.0);
  f.applySensors(in);
  f.applySensors(out);
  ASSERT_EQ(in.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<ImuSample>(in[0]));
  EXPECT_TRUE(std::holds_alternative<WheelSample>(in[1]));
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(std::get<GnssEpoch>(out[1]).obs.size(), 8u);
  ASSERT_EQ(f.timeline().size(), 1u);
  EXPECT_EQ(f.timeline()[0].type, "gnss_blockage");
}

TEST(GnssFaults, FewSatsKeepsStrongest) {
  FaultInjector f({{"gnss_few_sats", 0.0, 5.0, {{"count", 4}}}});
  auto b = batch(1.0);
  f.applySensors(b);
  const auto& obs = std::get<GnssEpoch>(b[1]).obs;
  ASSERT_EQ(obs.size(), 4u);
  for (const auto& o : obs) EXPECT_GE(o.cn0_dbhz, 38.0);
}

TEST(GnssFaults, NlosBiasesWeakest) {
  FaultInjector f({{"gnss_nlos", 0.0, 5.0, {{"count", 2}, {"bias_m", 25}}}});
  auto b = batch(1.0);
  const GnssEpoch ref = epoch(1.0);
  f.applySensors(b);
  const auto& obs = std::get<GnssEpoch>(b[1]).obs;
  ASSERT_EQ(obs.size(), 8u);
  int biased = 0;
  for (const auto& o : obs) {
    const auto& r = ref.obs[static_cast<std::size_t>(o.prn - 1)];
    const double d = o.pseudorange_m - r.pseudorange_m;
    if (d != 0.0) {
      ++biased;
      EXPECT_DOUBLE_EQ(d, 25.0);
      EXPECT_LE(r.cn0_dbhz, 32.0);  // the two weakest: 30, 32 dB-Hz
      EXPECT_DOUBLE_EQ(r.cn0_dbhz - o.cn0_dbhz, 8.0);
    }
  }
  EXPECT_EQ(biased, 2);
}

TEST(GnssFaults, RejectsUnknownParameter) {
  EXPECT_THROW(FaultInjector({{"gnss_few_sats", 0.0, 1.0, {{"sats", 3}}}}), std::runtime_error);
}

}  // namespace
}  // namespace gf::sim
