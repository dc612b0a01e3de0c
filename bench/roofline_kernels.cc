// The roofline's kernels, each compiled for one width by a target pragma (as
// lib/src/batch_<width>.cc compile the batch kernels), so that the default
// build measures every width the run-time dispatch may choose.
#include "roofline_kernels.h"

#include <immintrin.h>

namespace transforms::bench {

int lanes_of(Width width) { return width == Width::kSse2 ? 2 : width == Width::kAvx2 ? 4 : 8; }

int instructions_per_multiply_add(Width width) { return width == Width::kSse2 ? 2 : 1; }

// The loops over the accumulators are unrolled (pragma) so that the array
// lives in registers, not memory. Accumulators per width: at least latency x pipes independent chains (4-cycle
// FMA, 2 pipes: 8; sse2's multiply then add, 5 cycles, on four pipes: 10+),
// within the register file (16 xmm/ymm, 32 zmm) with b and c held too.
namespace {
constexpr int kChainsSse2 = 12;
constexpr int kChainsAvx2 = 12;
constexpr int kChainsAvx512 = 24;
}  // namespace

int multiply_adds_per_round(Width width) {
  return width == Width::kSse2 ? kChainsSse2 : width == Width::kAvx2 ? kChainsAvx2 : kChainsAvx512;
}

namespace {

// sse2 (the x86-64 baseline: the build's own flags).
double multiply_adds_sse2(std::int64_t rounds, double b, double c) {
  const __m128d vb = _mm_set1_pd(b), vc = _mm_set1_pd(c);
  __m128d acc[kChainsSse2];
#pragma GCC unroll 32
  for (int k = 0; k < kChainsSse2; ++k) acc[k] = _mm_set1_pd(1.0 + k);
  for (std::int64_t r = 0; r < rounds; ++r) {
#pragma GCC unroll 32
    for (int k = 0; k < kChainsSse2; ++k) acc[k] = _mm_add_pd(_mm_mul_pd(acc[k], vb), vc);
  }
  __m128d sum = acc[0];
  for (int k = 1; k < kChainsSse2; ++k) sum = _mm_add_pd(sum, acc[k]);
  double out[2];
  _mm_storeu_pd(out, sum);
  return out[0] + out[1];
}

void triad_sse2(std::size_t n, double* __restrict a, const double* __restrict b,
                const double* __restrict c, double s) {
  for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
}

}  // namespace

// Each wider kernel is compiled for its width by a target attribute (GCC and
// clang alike; clang has no #pragma GCC target). prefer-vector-width=512 is
// GCC's: clang's build only proves the bench runs.
#define TRANSFORMS_ROOFLINE_AVX2 __attribute__((target("avx2,fma")))
#if defined(__clang__)
#define TRANSFORMS_ROOFLINE_AVX512 __attribute__((target("avx512f,avx512vl,avx2,fma")))
#else
#define TRANSFORMS_ROOFLINE_AVX512 \
  __attribute__((target("avx512f,avx512vl,avx2,fma,prefer-vector-width=512")))
#endif

namespace {

TRANSFORMS_ROOFLINE_AVX2 double multiply_adds_avx2(std::int64_t rounds, double b, double c) {
  const __m256d vb = _mm256_set1_pd(b), vc = _mm256_set1_pd(c);
  __m256d acc[kChainsAvx2];
#pragma GCC unroll 32
  for (int k = 0; k < kChainsAvx2; ++k) acc[k] = _mm256_set1_pd(1.0 + k);
  for (std::int64_t r = 0; r < rounds; ++r) {
#pragma GCC unroll 32
    for (int k = 0; k < kChainsAvx2; ++k) acc[k] = _mm256_fmadd_pd(acc[k], vb, vc);
  }
  __m256d sum = acc[0];
  for (int k = 1; k < kChainsAvx2; ++k) sum = _mm256_add_pd(sum, acc[k]);
  double out[4];
  _mm256_storeu_pd(out, sum);
  return out[0] + out[1] + out[2] + out[3];
}

TRANSFORMS_ROOFLINE_AVX2 void triad_avx2(std::size_t n, double* __restrict a, const double* __restrict b,
                const double* __restrict c, double s) {
  for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
}

}  // namespace

namespace {

TRANSFORMS_ROOFLINE_AVX512 double multiply_adds_avx512(std::int64_t rounds, double b, double c) {
  const __m512d vb = _mm512_set1_pd(b), vc = _mm512_set1_pd(c);
  __m512d acc[kChainsAvx512];
#pragma GCC unroll 32
  for (int k = 0; k < kChainsAvx512; ++k) acc[k] = _mm512_set1_pd(1.0 + k);
  for (std::int64_t r = 0; r < rounds; ++r) {
#pragma GCC unroll 32
    for (int k = 0; k < kChainsAvx512; ++k) acc[k] = _mm512_fmadd_pd(acc[k], vb, vc);
  }
  __m512d sum = acc[0];
  for (int k = 1; k < kChainsAvx512; ++k) sum = _mm512_add_pd(sum, acc[k]);
  double out[8];
  _mm512_storeu_pd(out, sum);
  return out[0] + out[1] + out[2] + out[3] + out[4] + out[5] + out[6] + out[7];
}

TRANSFORMS_ROOFLINE_AVX512 void triad_avx512(std::size_t n, double* __restrict a, const double* __restrict b,
                  const double* __restrict c, double s) {
  for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
}

}  // namespace

double independent_multiply_adds(Width width, std::int64_t rounds, double b, double c) {
  switch (width) {
    case Width::kSse2: return multiply_adds_sse2(rounds, b, c);
    case Width::kAvx2: return multiply_adds_avx2(rounds, b, c);
    case Width::kAvx512: return multiply_adds_avx512(rounds, b, c);
  }
  return 0.0;
}

void triad(Width width, std::size_t n, double* a, const double* b, const double* c, double s) {
  switch (width) {
    case Width::kSse2: triad_sse2(n, a, b, c, s); return;
    case Width::kAvx2: triad_avx2(n, a, b, c, s); return;
    case Width::kAvx512: triad_avx512(n, a, b, c, s); return;
  }
}

}  // namespace transforms::bench
