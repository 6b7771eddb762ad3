// Dense-map update cost per keyframe at 640x480 on one core, on RGB-D frames rendered by the
// sim along the office3 loop (noise as in the scenarios), fused at ground-truth poses.
//   BM_MapFuseKeyframe   fuse one keyframe (filters, sub-map averaging, carving, insertion)
//   BM_MapKeyframeUpdate fuse one keyframe + re-pose the 9 previous ones (sliding window of 10
//                        after a re-optimization moved each by 3 mm / 0.2 deg)
// Counters: voxels and map memory (MB) at the end of a 60-keyframe pass (office3: ~111
// keyframes per 60 s). Run: ./build/bin/map_bench  (needs EGL; renders 20 s of office3 first).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <deque>
#include <string>
#include <vector>

#include "estimator/mapping/dense_map.hpp"
#include "bench/office3_route.hpp"
#include "sim/simulator.hpp"

namespace {

struct Keyframe {
  gf::RgbdFrame frame;
  gf::Pose T_w_c;
};

struct Data {
  std::vector<Keyframe> kfs;
  gf::CameraIntrinsics cam;
};

/// Every 4th camera frame of 20 s of office3 (~4 keyframes/s, as the estimator picks them).
const Data& data() {
  static const Data d = [] {
    gf::sim::Simulator sim(gf::bench::office3(20.0));
    const gf::Calibration calib = sim.calibration();
    Data out;
    out.cam = calib.cam;
    std::vector<gf::Measurement> batch;
    int n = 0;
    while (sim.next(batch)) {
      for (auto& m : batch) {
        auto* f = std::get_if<gf::RgbdFrame>(&m);
        if (!f || n++ % 4 != 0) continue;
        const auto& truth = sim.truth();
        const auto it = std::lower_bound(truth.begin(), truth.end(), f->t_ns,
                                         [](const gf::sim::TruthSample& s, gf::TimeNs t) { return s.t_ns < t; });
        if (it == truth.end()) continue;
        out.kfs.push_back({*f, it->T_w_b * calib.T_b_i * calib.T_i_c});
        out.kfs.back().frame.rgb = f->rgb.clone();
        out.kfs.back().frame.depth = f->depth.clone();
      }
      batch.clear();
    }
    return out;
  }();
  return d;
}

gf::Pose nudged(const gf::Pose& T, int k) {
  const double s = (k % 2 ? 1 : -1);
  return gf::Pose(T.q * gf::expSO3(Eigen::Vector3d(0, 0, s * 0.0035)), T.p + Eigen::Vector3d(0.003 * s, 0, 0));
}

void run(benchmark::State& state, bool repose) {
  const auto& kfs = data().kfs;
  gf::MapOptions o;
  o.enabled = true;
  auto map = std::make_unique<gf::DenseMap>(o, data().cam);
  std::deque<std::uint64_t> window;
  std::size_t i = 0, voxels = 0, bytes = 0;
  for (auto _ : state) {
    if (i == kfs.size()) {  // a new pass over the frames: a fresh map
      state.PauseTiming();
      voxels = map->stats().voxels;
      bytes = map->stats().memory_bytes;
      map = std::make_unique<gf::DenseMap>(o, data().cam);
      window.clear();
      i = 0;
      state.ResumeTiming();
    }
    map->fuseKeyframe(i, kfs[i].frame, kfs[i].T_w_c);
    if (repose)
      for (std::uint64_t id : window) map->updatePose(id, nudged(kfs[id].T_w_c, static_cast<int>(i)));
    window.push_back(i++);
    if (window.size() > 9) {
      map->freeze(window.front());
      window.pop_front();
    }
  }
  if (voxels == 0) {
    voxels = map->stats().voxels;
    bytes = map->stats().memory_bytes;
  }
  state.counters["voxels"] = static_cast<double>(voxels);
  state.counters["memory_MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["keyframes_per_pass"] = static_cast<double>(kfs.size());
}

void BM_MapFuseKeyframe(benchmark::State& state) { run(state, false); }
void BM_MapKeyframeUpdate(benchmark::State& state) { run(state, true); }
BENCHMARK(BM_MapFuseKeyframe)->Unit(benchmark::kMillisecond)->Iterations(120)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_MapKeyframeUpdate)->Unit(benchmark::kMillisecond)->Iterations(120)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
