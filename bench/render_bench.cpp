// Render and camera-model cost on the textured office at 640x480 (llvmpipe on CI machines).
// Run: ./build/bin/render_bench  (needs EGL; loads assets/worlds/office.xml).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "sim/render/camera_model.hpp"
#include "sim/render/renderer.hpp"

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

}  // namespace

BENCHMARK_MAIN();
