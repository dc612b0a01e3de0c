// The roofline of the batch paths: in the same run, what the machine can do
// and how close rotate_pairs and rotate_vectors (struct of arrays, the
// run-time dispatched kernel, as a user calls them) come to it, at N from L1
// to beyond the last-level cache.
//
//   BM_PeakMultiplyAdd_<width>  FMA-class lane instructions per second
//                               (roofline_kernels.h), each width the CPU runs
//   BM_TriadBytes/<n>           bytes per second of a[i] = b[i] + s c[i] over
//                               n doubles per array, compiled for the widest
//                               width: 32 bytes per element (two reads, one
//                               write, and the read of the written line that
//                               an ordinary store costs: write-allocate)
//   BM_RooflinePairs/<N>        rotate_pairs, N pairs (items: pairs)
//   BM_RooflineVectors/<N>      rotate_vectors kAuto, one rotation, N vectors
//
// bench_report divides: the compute limit of a path is the dispatched width's
// peak over the path's FMA-class instructions per item; its memory limit is
// the triad's bandwidth at the nearest footprint over the bytes it moves per
// item (counted as the triad's are). The binding limit is the smaller.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "bench_data.h"
#include "roofline_kernels.h"
#include "timed_loop.h"

namespace transforms::bench {
namespace {

/// The widest width the CPU runs: the one the run-time dispatch picks.
Width widest() {
  if (batch_kernel_supported(BatchKernel::kAvx512)) return Width::kAvx512;
  if (batch_kernel_supported(BatchKernel::kAvx2)) return Width::kAvx2;
  return Width::kSse2;
}

// --- the arithmetic peak ---------------------------------------------------------------

void peak_multiply_add(benchmark::State& state, Width width) {
  constexpr std::int64_t kRounds = 1 << 14;
  double b = 0.999999, c = 1e-6;  // acc -> c / (1 - b): no overflow, no subnormals
  for (auto _ : state) {
    benchmark::DoNotOptimize(b);
    benchmark::DoNotOptimize(c);
    const double sum = independent_multiply_adds(width, kRounds, b, c);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kRounds * multiply_adds_per_round(width) *
                          lanes_of(width) * instructions_per_multiply_add(width));
}

const bool kPeaksRegistered = [] {
  const struct {
    BatchKernel kernel;
    Width width;
  } widths[] = {{BatchKernel::kSse2, Width::kSse2},
                {BatchKernel::kAvx2, Width::kAvx2},
                {BatchKernel::kAvx512, Width::kAvx512}};
  for (const auto& w : widths) {
    if (!batch_kernel_supported(w.kernel)) continue;
    benchmark::RegisterBenchmark(
        (std::string("BM_PeakMultiplyAdd_") + batch_kernel_name(w.kernel)).c_str(),
        peak_multiply_add, w.width);
  }
  return true;
}();

// --- the memory bandwidth ------------------------------------------------------------

/// Bytes the triad moves per element: read b and c, write a, and read a's
/// line before writing it (write-allocate).
constexpr std::int64_t kTriadBytesPerElement = 32;

void BM_TriadBytes(benchmark::State& state) {
  const std::size_t n = items_of(state);
  // Three arrays in one Vec3Arrays: cache-line aligned, staggered (batch.h).
  Vec3Arrays arrays(n);
  const Vec3ArraysView v = arrays.view();
  for (std::size_t i = 0; i < n; ++i) v.y[i] = v.z[i] = 1.0;
  const Width width = widest();
  double s = 0.5;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s);
    triad(width, n, v.x.data(), v.y.data(), v.z.data(), s);
    benchmark::DoNotOptimize(v.x.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n) *
                          kTriadBytesPerElement);
}
// 2^8 ... 2^23 doubles per array: 8 KiB (L1) to 256 MiB (far beyond the LLC).
BENCHMARK(BM_TriadBytes)->RangeMultiplier(2)->Range(1 << 8, 1 << 23);

// --- the batch paths ---------------------------------------------------------------------

/// The largest N: 4 Mi pairs, 320 MiB of arrays (416 MiB moved per pass with
/// write-allocate): far beyond any last-level cache.
constexpr std::size_t kMaxRooflineN = std::size_t{1} << 22;

struct RooflineData {
  QuaternionArrays q;
  Vec3Arrays v, out;
};

// Seeded random inputs (kSeed + 1, so as not to repeat inputs()), made once.
RooflineData& roofline_data() {
  static RooflineData data = [] {
    std::mt19937_64 rng(kSeed + 1);
    RooflineData d{QuaternionArrays(kMaxRooflineN), Vec3Arrays(kMaxRooflineN),
                   Vec3Arrays(kMaxRooflineN)};
    for (std::size_t i = 0; i < kMaxRooflineN; ++i) {
      d.q.set(i, random_unit_quaternion(rng));
      d.v.set(i, Vec3{2.0 * uniform_unit_interval(rng) - 1.0,
                      2.0 * uniform_unit_interval(rng) - 1.0,
                      2.0 * uniform_unit_interval(rng) - 1.0});
    }
    return d;
  }();
  return data;
}

Vec3ArraysConstView first(const Vec3ArraysConstView& v, std::size_t n) {
  return {v.x.first(n), v.y.first(n), v.z.first(n)};
}
Vec3ArraysView first(const Vec3ArraysView& v, std::size_t n) {
  return {v.x.first(n), v.y.first(n), v.z.first(n)};
}

void roofline_sizes(benchmark::internal::Benchmark* b) {
  for (std::size_t n = 256; n <= kMaxRooflineN; n *= 4) b->Arg(static_cast<std::int64_t>(n));
}

void BM_RooflinePairs(benchmark::State& state) {
  const std::size_t n = items_of(state);
  RooflineData& d = roofline_data();
  const QuaternionArraysConstView all_q = std::as_const(d.q).view();
  const QuaternionArraysConstView q{all_q.w.first(n), all_q.x.first(n), all_q.y.first(n),
                                    all_q.z.first(n)};
  const Vec3ArraysConstView v = first(std::as_const(d.v).view(), n);
  const Vec3ArraysView out = first(d.out.view(), n);
  timed_passes(state, out.x.data(), [&] { rotate_pairs(q, v, out); });
}
BENCHMARK(BM_RooflinePairs)->Apply(roofline_sizes);

void BM_RooflineVectors(benchmark::State& state) {
  const std::size_t n = items_of(state);
  RooflineData& d = roofline_data();
  const Vec3ArraysConstView v = first(std::as_const(d.v).view(), n);
  const Vec3ArraysView out = first(d.out.view(), n);
  Quaternion q = d.q.get(0);
  timed_passes(state, out.x.data(), [&] {
    benchmark::DoNotOptimize(q);
    rotate_vectors(q, v, out);
  });
}
BENCHMARK(BM_RooflineVectors)->Apply(roofline_sizes);

}  // namespace
}  // namespace transforms::bench
