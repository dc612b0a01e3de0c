// main() for the rotation benchmarks: Google Benchmark's, plus the facts a
// reader of the JSON needs to interpret the numbers (seed, build flags).
#include <benchmark/benchmark.h>

#include <string>

#include "bench_data.h"

#ifndef TRANSFORMS_BENCH_BUILD
#define TRANSFORMS_BENCH_BUILD "unknown"
#endif
#ifndef TRANSFORMS_BENCH_FLAGS
#define TRANSFORMS_BENCH_FLAGS "unknown"
#endif

int main(int argc, char** argv) {
  benchmark::AddCustomContext("seed", std::to_string(transforms::bench::kSeed));
  benchmark::AddCustomContext("transforms_build", TRANSFORMS_BENCH_BUILD);
  benchmark::AddCustomContext("transforms_cxx_flags", TRANSFORMS_BENCH_FLAGS);
#if defined(__FP_FAST_FMA)
  benchmark::AddCustomContext("fma_available", "yes (the compiler may contract a*b+c)");
#else
  benchmark::AddCustomContext("fma_available", "no");
#endif
  benchmark::AddCustomContext("compiler", __VERSION__);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
