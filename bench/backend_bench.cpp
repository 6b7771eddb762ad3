// Back-end costs on one core, on a synthetic window like office3's (a robot driving at 0.5 m/s
// and turning, 15 Hz camera frames, 200 Hz IMU):
//   BM_ImuFactorEvaluate       one IMU factor: residual and the four Jacobians (autodiff)
//   BM_ImuFactorResidual       one IMU factor: residual only
//   BM_MarginalizeOldestFrame  a 10-frame window (IMU chain + the prior of the previous slide):
//                              Schur complement of the oldest frame's pose and speed-bias
// Run: taskset -c 0 ./build/bin/backend_bench
#include <benchmark/benchmark.h>

#include <array>
#include <memory>
#include <vector>

#include "estimator/factors/imu_factor.hpp"
#include "estimator/factors/marginalization.hpp"
#include "bench/bench_main.hpp"

namespace {

constexpr int kFrames = 10;
constexpr int kImuPerFrame = 13;  // 200 Hz IMU between 15 Hz frames
constexpr double kDt = 0.005;
const Eigen::Vector3d kGravity(0, 0, -9.81);

struct State {
  std::array<double, 7> pose{};
  std::array<double, 9> sb{};  // velocity, acc bias, gyro bias
};

/// A window of frames on a turning path, with the preintegration between each pair.
struct Window {
  std::vector<State> x;
  std::vector<std::shared_ptr<gf::ImuPreintegration>> pre;  // pre[k]: frame k-1 -> k (pre[0] unused)
  Window() : x(kFrames + 1), pre(kFrames + 1) {
    const double speed = 0.5, yaw_rate = 0.3;
    const Eigen::Vector3d gyr(0.001, -0.002, yaw_rate), ba(0.02, -0.01, 0.03), bg(0.001, 0.0005, -0.001);
    for (int k = 0; k <= kFrames; ++k) {
      const double t = k * kImuPerFrame * kDt, yaw = yaw_rate * t;
      const Eigen::Vector3d p(std::sin(yaw) * speed / yaw_rate, (1 - std::cos(yaw)) * speed / yaw_rate, 0.0);
      gf::poseToBlock(p, Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())), x[k].pose.data());
      const Eigen::Vector3d v(speed * std::cos(yaw), speed * std::sin(yaw), 0.0);
      for (int i = 0; i < 3; ++i) {
        x[k].sb[i] = v[i];
        x[k].sb[3 + i] = ba[i];
        x[k].sb[6 + i] = bg[i];
      }
      if (k == 0) continue;
      const Eigen::Vector3d acc = Eigen::Vector3d(0, speed * yaw_rate, 9.81) + ba;  // centripetal + gravity
      pre[k] = std::make_shared<gf::ImuPreintegration>(acc, gyr + bg, ba, bg, gf::ImuNoise{});
      for (int s = 0; s < kImuPerFrame; ++s) pre[k]->push(kDt, acc, gyr + bg);
    }
  }
};

void evaluateImu(benchmark::State& state, bool jacobians) {
  Window w;
  std::unique_ptr<ceres::CostFunction> f(gf::ImuFactor::create(w.pre[1], kGravity));
  const double* params[] = {w.x[0].pose.data(), w.x[0].sb.data(), w.x[1].pose.data(), w.x[1].sb.data()};
  double r[15];
  std::array<double, 15 * 7> j0{}, j2{};
  std::array<double, 15 * 9> j1{}, j3{};
  double* jac[] = {j0.data(), j1.data(), j2.data(), j3.data()};
  for (auto _ : state) {
    f->Evaluate(params, r, jacobians ? jac : nullptr);
    benchmark::DoNotOptimize(r[0]);
  }
}

void BM_ImuFactorEvaluate(benchmark::State& state) { evaluateImu(state, true); }
void BM_ImuFactorResidual(benchmark::State& state) { evaluateImu(state, false); }

void BM_MarginalizeOldestFrame(benchmark::State& state) {
  Window w;
  std::vector<std::unique_ptr<ceres::CostFunction>> imu;
  for (int k = 1; k <= kFrames; ++k) imu.emplace_back(gf::ImuFactor::create(w.pre[k], kGravity));
  // The previous slide's prior: the whole window marginalized once, frames 0..9 kept.
  gf::MarginalizationInfo first;
  for (int k = 1; k <= kFrames; ++k)
    first.addResidualBlock(imu[k - 1].get(), nullptr,
                           {w.x[k - 1].pose.data(), w.x[k - 1].sb.data(), w.x[k].pose.data(), w.x[k].sb.data()},
                           k == kFrames ? std::vector<int>{2, 3} : std::vector<int>{});
  first.marginalize();
  auto prior_info = std::make_shared<const gf::MarginalizationInfo>(first);
  gf::MarginalizationFactor prior(prior_info);
  std::size_t kept_dim = 0;
  for (auto _ : state) {
    gf::MarginalizationInfo info;
    info.addResidualBlock(&prior, nullptr, prior.blocks(), {0, 1});
    info.addResidualBlock(imu[0].get(), nullptr,
                          {w.x[0].pose.data(), w.x[0].sb.data(), w.x[1].pose.data(), w.x[1].sb.data()}, {0, 1});
    info.marginalize();
    kept_dim = static_cast<std::size_t>(info.keptTangentDim());
    benchmark::DoNotOptimize(kept_dim);
  }
  state.counters["kept_dim"] = static_cast<double>(kept_dim);
}

BENCHMARK(BM_ImuFactorEvaluate)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ImuFactorResidual)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MarginalizeOldestFrame)->Unit(benchmark::kMillisecond);

}  // namespace

GF_BENCHMARK_MAIN_WITH_MEMORY_POLICY();
