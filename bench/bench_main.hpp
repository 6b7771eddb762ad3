// main() of the estimator's benchmarks: Google Benchmark's, under the memory policy the
// groundfusion CLI runs the estimator with (estimator/runtime/memory_policy.hpp), so the
// figures are those of the real process.
#pragma once

#include <benchmark/benchmark.h>

#include "estimator/runtime/memory_policy.hpp"

#define GF_BENCHMARK_MAIN_WITH_MEMORY_POLICY()                      \
  int main(int argc, char** argv) {                                 \
    gf::keepFreedMemoryInProcess();                                 \
    benchmark::Initialize(&argc, argv);                             \
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1; \
    benchmark::RunSpecifiedBenchmarks();                            \
    benchmark::Shutdown();                                          \
    return 0;                                                       \
  }                                                                 \
  static_assert(true, "")
