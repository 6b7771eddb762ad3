// Render and camera-model cost on the textured office at 640x480 (llvmpipe on CI machines).
// Run: ./build/bin/render_bench  (needs EGL; loads assets/worlds/office.xml).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <chrono>
#include <vector>

#include "sim/render/camera_model.hpp"
#include "sim/render/renderer.hpp"
#include "sim/simulator.hpp"

namespace {

struct Office {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  int cam = -1;
  Office() {
    const std::string path = std::string(GF_SOURCE_DATA_DIR) + "/assets/worlds/office.xml";
    char err[1000] = "";
    m = mj_loadXML(path.c_str(), nullptr, err, sizeof(err));
    if (!m) throw std::runtime_error(std::string("render_bench: ") + err);
    d = mj_makeData(m);
    cam = mj_name2id(m, mjOBJ_CAMERA, "test_cam");
    mj_forward(m, d);
  }
  ~Office() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  // Move the test camera along the south leg of the loop (frame i), 0.3 m high, looking +x.
  void step(int i) {
    m->cam_pos[3 * cam] = -3.0 + 0.05 * (i % 120);
    m->cam_pos[3 * cam + 1] = -2.5;
    mj_forward(m, d);
  }
};

void BM_RenderRgbd(benchmark::State& state) {
  Office office;
  gf::sim::Renderer r(office.m, 640, 480);
  cv::Mat rgb, depth;
  int i = 0;
  for (auto _ : state) {
    office.step(i++);
    r.render(office.m, office.d, office.cam, rgb, depth);
    benchmark::DoNotOptimize(rgb.data);
  }
}
BENCHMARK(BM_RenderRgbd)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_RenderRgbdSegmentation(benchmark::State& state) {
  Office office;
  gf::sim::Renderer r(office.m, 640, 480);
  cv::Mat rgb, depth, seg;
  int i = 0;
  for (auto _ : state) {
    office.step(i++);
    r.render(office.m, office.d, office.cam, rgb, depth, &seg);
    benchmark::DoNotOptimize(seg.data);
  }
}
BENCHMARK(BM_RenderRgbdSegmentation)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_CameraSensorModel(benchmark::State& state) {
  Office office;
  gf::sim::Renderer r(office.m, 640, 480);
  cv::Mat rgb, depth;
  r.render(office.m, office.d, office.cam, rgb, depth);
  gf::sim::CameraConfig cfg;
  cfg.depth_edge_dropout = state.range(0) != 0;
  gf::sim::CameraSensorModel model(cfg, 1);
  for (auto _ : state) {
    gf::RgbdFrame f = model.apply(0, rgb, depth);
    benchmark::DoNotOptimize(f.depth.data);
  }
}
BENCHMARK(BM_CameraSensorModel)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Whole-sim real-time factor per world: 640x480 RGB-D at 15 Hz + IMU 200 Hz + wheel 25 Hz,
// driving 0.5 m/s straight with a turn on the spot (arg 1 = 1: motion blur on, 30 ms exposure,
// 8 sub-frames). One iteration each; counter rtf = simulated s / wall s.
const char* const kWorlds[] = {"office", "darkroom", "wall", "hall", "corridor",
                               "carpet_loop", "slope", "rough", "flat"};

void BM_SimWorld(benchmark::State& state) {
  const std::string world = kWorlds[state.range(0)];
  const bool blur = state.range(1) != 0;
  gf::sim::SimConfig c;
  c.world_path = std::string(GF_SOURCE_DATA_DIR) + "/assets/worlds/" + world + ".xml";
  c.robot_path = std::string(GF_SOURCE_DATA_DIR) + "/assets/robot/robot.xml";
  c.duration_s = blur ? 4.0 : 8.0;
  c.route.commands = {{0.0, 5.0, 0.5, 0.0}, {5.0, 6.0, 0.0, 0.8}, {6.0, 8.0, 0.5, 0.0}};
  if (blur) c.faults.push_back({"motion_blur", 0.0, c.duration_s, {{"exposure_s", 0.03}}});
  double wall_s = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    gf::sim::Simulator sim(c);
    std::vector<gf::Measurement> out;
    while (sim.next(out)) out.clear();
    wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  state.SetLabel(world + (blur ? "+blur" : ""));
  state.counters["rtf"] = c.duration_s / wall_s;
}
BENCHMARK(BM_SimWorld)
    ->ArgsProduct({{0, 1, 2, 3, 4, 5, 6, 7, 8}, {0, 1}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
