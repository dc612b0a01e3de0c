// The batch kernels for AVX2 + FMA (four doubles per register). The target is
// set here, for this file's functions only, so the library as a whole stays
// portable; batch.cc calls them only where the CPU reports both features.
#include "batch_kernels.h"

#if TRANSFORMS_BATCH_X86

#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2,fma"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2,fma")
#endif

#define TRANSFORMS_BATCH_TABLE kBatchKernelsAvx2
#define TRANSFORMS_BATCH_NAME "avx2"
#define TRANSFORMS_BATCH_ISA avx2
#include "batch_kernels.inc"

#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif

#endif  // TRANSFORMS_BATCH_X86
