// Front-end cost per camera frame at 640x480 on one core, on 10 s of the office3 loop rendered by
// the sim (150 features, the estimator's default tracker options):
//   BM_TrackerTrack    FeatureTracker::track, the whole front end of one frame
//   BM_GrayAndPyramid  BGR -> gray and the KLT pyramid (3 levels, 21x21 window)
//   BM_KltStep         forward KLT of 150 corners from the previous pyramid
//   BM_DetectCorners   Shi-Tomasi corners on the whole image, 150 wanted, spacing mask
// Run: taskset -c 0 ./build/bin/frontend_bench   (needs EGL; renders the frames first), or
// GF_BENCH_DATASET=DIR for the first 150 frames of a recorded dataset. Under the CLI's memory
// policy (estimator/runtime/memory_policy.hpp).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "bench/office3_route.hpp"
#include "estimator/frontend/feature_tracker.hpp"
#include "estimator/io/dataset_reader.hpp"
#include "bench/bench_main.hpp"

namespace {

struct Frames {
  std::vector<gf::RgbdFrame> rgbd;
  gf::CameraIntrinsics cam;
};

/// The first 150 frames of $GF_BENCH_DATASET (a `record` folder) when set, else rendered.
const Frames& frames() {
  static const Frames d = [] {
    Frames out;
    if (const char* dir = std::getenv("GF_BENCH_DATASET")) {
      gf::DatasetReader reader(dir);
      out.cam = reader.calibration().cam;
      for (gf::Measurement m; out.rgbd.size() < 150 && reader.next(m);)
        if (auto* f = std::get_if<gf::RgbdFrame>(&m)) out.rgbd.push_back(*f);
      return out;
    }
    gf::sim::Simulator sim(gf::bench::office3(10.0));
    out.cam = sim.calibration().cam;
    std::vector<gf::Measurement> batch;
    while (sim.next(batch)) {
      for (auto& m : batch)
        if (auto* f = std::get_if<gf::RgbdFrame>(&m)) {
          out.rgbd.push_back(*f);
          out.rgbd.back().rgb = f->rgb.clone();
          out.rgbd.back().depth = f->depth.clone();
        }
      batch.clear();
    }
    return out;
  }();
  return d;
}

cv::Mat gray(std::size_t i) {
  if (frames().rgbd.empty()) throw std::runtime_error("frontend_bench: no camera frames to run on");
  cv::Mat g;
  cv::cvtColor(frames().rgbd[i % frames().rgbd.size()].rgb, g, cv::COLOR_BGR2GRAY);
  return g;
}

void BM_TrackerTrack(benchmark::State& state) {
  if (frames().rgbd.empty()) {
    state.SkipWithError("no camera frames");
    return;
  }
  const gf::TrackerOptions o;
  gf::FeatureTracker tracker(o, gf::CameraModel(frames().cam));
  std::size_t i = 0, features = 0;
  double ms_track = 0, ms_detect = 0;
  for (auto _ : state) {
    if (i == frames().rgbd.size()) {  // wrap around: a jump, so start the tracks afresh
      tracker.reset();
      i = 0;
    }
    const gf::FrameFeatures ff = tracker.track(frames().rgbd[i++]);
    features += ff.features.size();
    ms_track += ff.ms_track;
    ms_detect += ff.ms_detect;
  }
  const auto avg = [](double v) { return benchmark::Counter(v, benchmark::Counter::kAvgIterations); };
  state.counters["features"] = avg(static_cast<double>(features));
  state.counters["klt_ms"] = avg(ms_track);
  state.counters["detect_ms"] = avg(ms_detect);
}

void BM_GrayAndPyramid(benchmark::State& state) {
  std::size_t i = 0;
  std::vector<cv::Mat> pyr;
  for (auto _ : state) {
    const cv::Mat g = gray(i++);
    cv::buildOpticalFlowPyramid(g, pyr, cv::Size(21, 21), 3, true);
    benchmark::DoNotOptimize(pyr.data());
  }
}

void BM_KltStep(benchmark::State& state) {
  const std::size_t n = frames().rgbd.size();
  if (n < 2) {
    state.SkipWithError("needs two camera frames");
    return;
  }
  std::vector<std::vector<cv::Mat>> pyr(n);
  std::vector<std::vector<cv::Point2f>> corners(n);
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Mat g = gray(i);
    cv::buildOpticalFlowPyramid(g, pyr[i], cv::Size(21, 21), 3, true);
    cv::goodFeaturesToTrack(g, corners[i], 150, 0.01, 30);
  }
  std::size_t i = 0;
  std::vector<cv::Point2f> cur;
  std::vector<unsigned char> status;
  std::vector<float> err;
  for (auto _ : state) {
    const std::size_t a = i % (n - 1);
    ++i;
    cur = corners[a];
    cv::calcOpticalFlowPyrLK(pyr[a], pyr[a + 1], corners[a], cur, status, err, cv::Size(21, 21), 3,
                             cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01),
                             cv::OPTFLOW_USE_INITIAL_FLOW);
    benchmark::DoNotOptimize(status.data());
  }
}

void BM_DetectCorners(benchmark::State& state) {
  std::size_t i = 0;
  std::vector<cv::Point2f> corners;
  for (auto _ : state) {
    state.PauseTiming();
    const cv::Mat g = gray(i++);
    cv::Mat mask(g.size(), CV_8UC1, cv::Scalar(255));
    state.ResumeTiming();
    cv::goodFeaturesToTrack(g, corners, 150, 0.01, 30, mask);
    benchmark::DoNotOptimize(corners.data());
  }
}

BENCHMARK(BM_TrackerTrack)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_GrayAndPyramid)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_KltStep)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_DetectCorners)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

GF_BENCHMARK_MAIN_WITH_MEMORY_POLICY();
