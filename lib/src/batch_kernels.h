// The batch kernels (internal): one table of loops per instruction set, chosen
// at run time by batch.cc.
//
// The loops themselves are written once, in batch_kernels.inc, and compiled
// into each table by a file that includes it under its own target:
// batch_sse2.cc (the build's own flags: SSE2 in the default x86-64 build),
// batch_avx2.cc (AVX2 + FMA) and batch_avx512.cc (AVX-512F/VL + FMA). The
// target is set by a pragma in the file, not by compile flags, so that any
// build of the file (the library, a mutant's copy) gets it, and the rest of
// the library stays portable.
#pragma once

#include <cstddef>

#include "transforms/quaternion.h"
#include "transforms/vector.h"

// x86 only: elsewhere the baseline table is the only one.
#if defined(__x86_64__) || defined(__i386__)
#define TRANSFORMS_BATCH_X86 1
#else
#define TRANSFORMS_BATCH_X86 0
#endif

namespace transforms::detail {

/// The loops of one instruction set. One rotation (qw, qx, qy, qz) on n
/// vectors, or n pairs; for each layout and method, a separate loop for
/// in place (output arrays == input arrays), so that every loop's arrays can
/// be restrict-qualified.
struct BatchKernelTable {
  const char* name;
  using Soa = void (*)(double qw, double qx, double qy, double qz, std::size_t n, const double* vx,
                       const double* vy, const double* vz, double* ox, double* oy, double* oz);
  using SoaInPlace = void (*)(double qw, double qx, double qy, double qz, std::size_t n, double* x,
                              double* y, double* z);
  using Aos = void (*)(double qw, double qx, double qy, double qz, std::size_t n, const Vec3* v,
                       Vec3* out);
  using AosInPlace = void (*)(double qw, double qx, double qy, double qz, std::size_t n, Vec3* v);
  using PairsSoa = void (*)(std::size_t n, const double* qw, const double* qx, const double* qy,
                            const double* qz, const double* vx, const double* vy, const double* vz,
                            double* ox, double* oy, double* oz);
  using PairsSoaInPlace = void (*)(std::size_t n, const double* qw, const double* qx,
                                   const double* qy, const double* qz, double* x, double* y,
                                   double* z);
  using PairsAos = void (*)(std::size_t n, const Quaternion* q, const Vec3* v, Vec3* out);
  using PairsAosInPlace = void (*)(std::size_t n, const Quaternion* q, Vec3* v);

  // [0] the sandwich, [1] the matrix.
  Soa soa[2];
  SoaInPlace soa_in_place[2];
  Aos aos[2];
  AosInPlace aos_in_place[2];
  PairsSoa pairs_soa[2];
  PairsSoaInPlace pairs_soa_in_place[2];
  PairsAos pairs_aos[2];
  PairsAosInPlace pairs_aos_in_place[2];
};

/// Compiled with the build's flags (batch_sse2.cc).
extern const BatchKernelTable kBatchKernelsBaseline;
#if TRANSFORMS_BATCH_X86
/// Compiled for AVX2 + FMA (batch_avx2.cc); run only where the CPU has both.
extern const BatchKernelTable kBatchKernelsAvx2;
/// Compiled for AVX-512F/VL + FMA (batch_avx512.cc); run only where the CPU
/// has them.
extern const BatchKernelTable kBatchKernelsAvx512;
#endif

}  // namespace transforms::detail
