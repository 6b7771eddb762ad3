// groundfusion bench: per-frame estimator latency (front-end, solve, total: p50/p90/p99/max)
// and the real-time factor on a recorded dataset. The dataset is streamed (memory stays flat
// for any length); only the estimator's time counts, not the reading and PNG decoding.
#include <chrono>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "estimator/backend/estimator.hpp"
#include "estimator/io/dataset_reader.hpp"
#include "estimator/io/strict_yaml.hpp"
#include "scenarios/core/data_paths.hpp"
#include "scenarios/run/metrics.hpp"
#include "tools/cli/commands.hpp"

namespace gf::cli {
namespace {

struct BenchArgs {
  std::string dataset;
  std::string config;
  std::vector<std::string> sets;
  bool json = false;
};

nlohmann::json stats(const std::vector<double>& v) {
  return {{"p50", percentile(v, 50)}, {"p90", percentile(v, 90)}, {"p99", percentile(v, 99)},
          {"max", percentile(v, 100)}};
}

int runBench(const BenchArgs& a) {
  DatasetReader reader(a.dataset);
  const auto opts = loadEstimatorOptions(a.config.empty() ? assetPath("config/estimator.yaml") : a.config, a.sets);
  Estimator est(opts, reader.calibration());
  double wall_s = 0;
  TimeNs first = 0, last = 0;
  std::size_t count = 0;
  for (Measurement m; reader.next(m); ++count) {
    const auto t0 = std::chrono::steady_clock::now();
    est.feed(m);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    last = timeOf(m);
    if (count == 0) first = last;
  }
  if (count == 0) throw InputError(a.dataset + ": dataset holds no measurements");
  const double span_s = toSec(last - first);
  std::vector<double> fe, build, so, marg, rest, tot;
  for (const auto& t : est.timings()) {
    fe.push_back(t.frontend_ms);
    build.push_back(t.build_ms);
    so.push_back(t.solve_ms);
    marg.push_back(t.marginalize_ms);
    // Monitors, outlier removal, initialization, depth triangulation, events and outputs.
    rest.push_back(t.total_ms - t.frontend_ms - t.build_ms - t.solve_ms - t.marginalize_ms);
    tot.push_back(t.total_ms);
  }
  const double frames = static_cast<double>(std::max<std::size_t>(tot.size(), 1));
  double frames_ms = 0;
  for (double t : tot) frames_ms += t;
  // Outside the camera frames: IMU and wheel preintegration and the sample buffers (a frame is
  // processed inside the feed of the IMU sample that completes its interval).
  const double between_ms = (1e3 * wall_s - frames_ms) / frames;
  nlohmann::json j = {{"frames", tot.size()}, {"data_s", span_s}, {"wall_s", wall_s},
                      {"realtime_factor", wall_s > 0 ? span_s / wall_s : 0.0},
                      {"frame_ms_p50", percentile(tot, 50)}, {"frame_ms_p90", percentile(tot, 90)},
                      {"frame_ms_p99", percentile(tot, 99)}, {"frame_ms_max", percentile(tot, 100)},
                      {"frontend_ms", stats(fe)}, {"build_ms", stats(build)}, {"solve_ms", stats(so)},
                      {"marginalize_ms", stats(marg)}, {"rest_ms", stats(rest)}, {"total_ms", stats(tot)},
                      {"between_frames_ms_per_frame", between_ms},
                      {"estimator_ms_per_frame", 1e3 * wall_s / frames}};
  if (a.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("{} frames, {:.1f} s of data in {:.2f} s: real-time factor {:.2f}\n",
                           tot.size(), span_s, wall_s, j["realtime_factor"].get<double>());
  std::cout << fmt::format("{:<14} {:>8} {:>8} {:>8} {:>8}\n", "ms/frame", "p50", "p90", "p99", "max");
  for (const char* k : {"frontend_ms", "build_ms", "solve_ms", "marginalize_ms", "rest_ms", "total_ms"})
    std::cout << fmt::format("{:<14} {:>8.2f} {:>8.2f} {:>8.2f} {:>8.2f}\n", k, j[k]["p50"].get<double>(),
                             j[k]["p90"].get<double>(), j[k]["p99"].get<double>(), j[k]["max"].get<double>());
  std::cout << fmt::format("between frames (IMU/wheel preintegration, buffers): {:.2f} ms per camera frame; "
                           "estimator in all: {:.2f} ms per camera frame\n",
                           between_ms, j["estimator_ms_per_frame"].get<double>());
  return 0;
}

void setupBench(CLI::App& app, int& rc) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Estimator latency percentiles and real-time factor on a dataset");
  cmd->add_option("dataset", a->dataset, "Dataset folder (from record)")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--config", a->config, "Estimator YAML (default assets/config/estimator.yaml)");
  cmd->add_option("--set", a->sets, "Estimator override key=value (repeatable)");
  cmd->add_flag("--json", a->json, "Print JSON (keys frame_ms_p50, frame_ms_p99, realtime_factor, ...)");
  cmd->callback([a, &rc] { rc = runBench(*a); });
}

}  // namespace
}  // namespace gf::cli

GF_REGISTER_COMMAND(bench, gf::cli::setupBench);
