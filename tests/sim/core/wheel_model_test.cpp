// Wheel-encoder model without MuJoCo: ticks, nominal radius/track, sampling.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "sim/sensors/wheel_model.hpp"

namespace gf::sim {
namespace {

// Wheels turning at constant rates (rad/s) at 1 kHz for duration_s.
std::vector<WheelSample> spin(WheelEncoderModel& w, double rate_l, double rate_r,
                              double duration_s) {
  std::vector<WheelSample> out;
  for (int k = 0; k <= static_cast<int>(duration_s * 1000); ++k) {
    w.addTrueSample(k * 1000000LL, 0.3 + rate_l * k * 1e-3, -1.0 + rate_r * k * 1e-3, out);
  }
  return out;
}

TEST(WheelModel, StraightSpeedUsesNominalRadius) {
  WheelConfig cfg;
  cfg.radius_error = 0.01;
  WheelEncoderModel w(cfg, 0.1, 0.4, 1);
  const auto out = spin(w, 5.0, 5.0, 2.0);  // true speed 0.5 m/s
  ASSERT_EQ(out.size(), 50u);               // k = 1..50 at 25 Hz
  EXPECT_EQ(out.front().t_ns, 40000000);
  double mean = 0;
  for (const auto& s : out) mean += s.v_mps / out.size();
  EXPECT_NEAR(mean, 0.5 * 1.01, 1e-3);  // quantisation averages out
  for (const auto& s : out) EXPECT_NEAR(s.v_mps, 0.505, w.speedQuantum() + 1e-9);
  // 2 s * 5 rad/s = 10 rad = 1.5915 rev -> 6518.9 ticks
  EXPECT_EQ(out.back().ticks_left, static_cast<std::int64_t>(std::floor(10.0 / (2 * M_PI) * 4096)));
  EXPECT_EQ(out.back().ticks_left, out.back().ticks_right);
}

TEST(WheelModel, TurnRateUsesNominalTrack) {
  WheelConfig cfg;
  cfg.radius_error = 0;
  cfg.track_error = -0.02;
  WheelEncoderModel w(cfg, 0.1, 0.4, 1);
  const auto out = spin(w, -2.0, 2.0, 4.0);  // true omega = 2 * 0.2 / 0.4 = 1 rad/s
  double mean_w = 0, mean_v = 0;
  for (const auto& s : out) {
    mean_w += s.omega_radps / out.size();
    mean_v += s.v_mps / out.size();
  }
  EXPECT_NEAR(mean_w, 1.0 / 0.98, 2e-3);
  EXPECT_NEAR(mean_v, 0.0, 1e-3);
  EXPECT_NEAR(w.nominalTrack(), 0.392, 1e-12);
}

TEST(WheelModel, NoiseIsSeededAndHasConfiguredStd) {
  WheelConfig cfg;
  cfg.v_noise_std = 0.02;
  WheelEncoderModel a(cfg, 0.1, 0.4, 5), b(cfg, 0.1, 0.4, 5);
  const auto oa = spin(a, 5, 5, 40.0), ob = spin(b, 5, 5, 40.0);
  ASSERT_EQ(oa.size(), ob.size());
  double s2 = 0;
  for (std::size_t i = 0; i < oa.size(); ++i) {
    EXPECT_EQ(oa[i].v_mps, ob[i].v_mps);
    s2 += std::pow(oa[i].v_mps - 0.5025, 2);
  }
  EXPECT_NEAR(std::sqrt(s2 / oa.size()), 0.02, 0.003);
}

}  // namespace
}  // namespace gf::sim
