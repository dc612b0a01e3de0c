// The reference loops the issue measures "how close to the hardware" against:
// what a careful programmer writes inline at the call site, with no library
// call and no argument checks: a restrict-qualified struct-of-arrays loop the
// compiler vectorizes. They live here, in the benchmark, compiled with the
// benchmark's flags; the library's batch functions are the same arithmetic
// behind an out-of-line call (plus O(1) argument checks).
//
// They are kept out of line on purpose (noinline): inlined into the benchmark
// loop, GCC 12 drops the restrict promise of the parameters and versions the
// loop for aliasing or gives up vectorizing it (the pairs loop under
// -march=native ran at ~0.65 G pairs/s inlined against ~1.1 out of line), and
// the reference is meant to be the best plain loop, not the unluckiest.
//
// Two builds of each: <kWithBenchFlags> (instantiated where called, with the
// benchmark's flags) and <kNative>, instantiated only in plain_native.cc,
// which is compiled with -march=native in every build: the "plain native
// loop" the default build's batch, dispatched at run time, is measured
// against.
#pragma once

#include <cstddef>

#include "transforms/transforms.h"

namespace transforms::bench {

inline constexpr int kWithBenchFlags = 0;
inline constexpr int kNative = 1;

/// out = R v for n vectors in three arrays each.
template <int kBuild = kWithBenchFlags>
[[gnu::noinline]] void plain_matrix_loop(const Mat3& r, std::size_t n, const double* __restrict x,
                                         const double* __restrict y, const double* __restrict z,
                                         double* __restrict ox, double* __restrict oy,
                                         double* __restrict oz) {
  const double r00 = r(0, 0), r01 = r(0, 1), r02 = r(0, 2);
  const double r10 = r(1, 0), r11 = r(1, 1), r12 = r(1, 2);
  const double r20 = r(2, 0), r21 = r(2, 1), r22 = r(2, 2);
  for (std::size_t i = 0; i < n; ++i) {
    ox[i] = r00 * x[i] + r01 * y[i] + r02 * z[i];
    oy[i] = r10 * x[i] + r11 * y[i] + r12 * z[i];
    oz[i] = r20 * x[i] + r21 * y[i] + r22 * z[i];
  }
}

/// out[i] = q[i] v[i] (v + 2 u x (u x v + w v)) for n pairs in arrays.
template <int kBuild = kWithBenchFlags>
[[gnu::noinline]] void plain_pairs_loop(std::size_t n, const double* __restrict qw,
                                        const double* __restrict qx, const double* __restrict qy,
                                        const double* __restrict qz, const double* __restrict x,
                                        const double* __restrict y, const double* __restrict z,
                                        double* __restrict ox, double* __restrict oy,
                                        double* __restrict oz) {
  for (std::size_t i = 0; i < n; ++i) {
    const double w = qw[i], ux = qx[i], uy = qy[i], uz = qz[i];
    const double tx = w * x[i] + uy * z[i] - uz * y[i];
    const double ty = w * y[i] + uz * x[i] - ux * z[i];
    const double tz = w * z[i] + ux * y[i] - uy * x[i];
    ox[i] = x[i] + 2.0 * (uy * tz - uz * ty);
    oy[i] = y[i] + 2.0 * (uz * tx - ux * tz);
    oz[i] = z[i] + 2.0 * (ux * ty - uy * tx);
  }
}

// Defined in plain_native.cc only (compiled with -march=native).
extern template void plain_matrix_loop<kNative>(const Mat3&, std::size_t, const double*,
                                                const double*, const double*, double*, double*,
                                                double*);
extern template void plain_pairs_loop<kNative>(std::size_t, const double*, const double*,
                                               const double*, const double*, const double*,
                                               const double*, const double*, double*, double*,
                                               double*);

}  // namespace transforms::bench
