// The machine's two limits, measured in the same run as the batch paths
// (roofline_bench.cc): the arithmetic peak of each dispatch width (a kernel
// of independent multiply-adds, compiled for that width in
// roofline_kernels.cc) and the memory bandwidth (a STREAM-like triad,
// a[i] = b[i] + s c[i], compiled for the widest width the CPU runs).
#pragma once

#include <cstddef>
#include <cstdint>

namespace transforms::bench {

/// The widths, in the order of transforms::BatchKernel's kSse2, kAvx2, kAvx512.
enum class Width { kSse2, kAvx2, kAvx512 };

/// Lanes (doubles) per register of a width.
int lanes_of(Width width);

/// FMA-class instructions per multiply-add: 1 where the width has FMA (avx2,
/// avx512), 2 for sse2 (a multiply and an add).
int instructions_per_multiply_add(Width width);

/// Runs `rounds` rounds of independent multiply-adds acc = acc * b + c, one per
/// accumulator register (enough of them to cover the latency of two pipes),
/// and returns a sum of the accumulators (so nothing is dead code). Each
/// round is multiply_adds_per_round(width) multiply-adds of lanes_of(width)
/// lanes. Precondition: the CPU runs `width`.
double independent_multiply_adds(Width width, std::int64_t rounds, double b, double c);
int multiply_adds_per_round(Width width);

/// a[i] = b[i] + s c[i] for i < n, compiled for `width`.
void triad(Width width, std::size_t n, double* a, const double* b, const double* c, double s);

}  // namespace transforms::bench
