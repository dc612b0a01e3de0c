// main() for the rotation benchmarks: Google Benchmark's, plus the facts a
// reader of the JSON needs to interpret the numbers (seed, build flags).
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

#include "bench_data.h"

#ifndef TRANSFORMS_BENCH_BUILD
#define TRANSFORMS_BENCH_BUILD "unknown"
#endif
#ifndef TRANSFORMS_BENCH_FLAGS
#define TRANSFORMS_BENCH_FLAGS "unknown"
#endif

namespace {

// The CPU's name as the kernel reports it (lscpu's "Model name"), or "unknown".
std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  }
  return "unknown";
}

// The CPUs this process may run on (Cpus_allowed_list in /proc/self/status):
// shows whether the run was pinned (ci/bench.sh TRANSFORMS_BENCH_CPU).
std::string cpus_allowed() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("Cpus_allowed_list:", 0) == 0) {
      return line.substr(line.find_first_not_of(" \t", line.find(':') + 1));
    }
  }
  return "unknown";
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::AddCustomContext("cpu_model", cpu_model());
  benchmark::AddCustomContext("cpus_allowed", cpus_allowed());
  benchmark::AddCustomContext("seed", std::to_string(transforms::bench::kSeed));
  benchmark::AddCustomContext("transforms_build", TRANSFORMS_BENCH_BUILD);
  benchmark::AddCustomContext("transforms_cxx_flags", TRANSFORMS_BENCH_FLAGS);
#if defined(__FP_FAST_FMA)
  benchmark::AddCustomContext("fma_available", "yes (the compiler may contract a*b+c)");
#else
  benchmark::AddCustomContext("fma_available", "no");
#endif
  benchmark::AddCustomContext("compiler", __VERSION__);
  // The batch kernel the run-time dispatch chose (TRANSFORMS_BATCH_KERNEL, else
  // the widest this CPU runs): the one behind every BM_RotateVectors* and
  // BM_RotatePairs* without a _<kernel> suffix.
  benchmark::AddCustomContext("batch_kernel",
                              transforms::batch_kernel_name(transforms::batch_kernel()));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
