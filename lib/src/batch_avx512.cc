// The batch kernels for AVX-512 (F and VL) + FMA: eight doubles per register.
// The target is set here, for this file's functions only (see batch_avx2.cc);
// with GCC the vectorizer is also told to prefer 512-bit vectors (its default
// may pick 256 bits for some tunings). batch.cc calls them only where the CPU
// (and the OS, which must save the registers) reports the features.
#include "batch_kernels.h"

#if TRANSFORMS_BATCH_X86

#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx512f,avx512vl,avx2,fma"))), \
                             apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx512f,avx512vl,avx2,fma,prefer-vector-width=512")
#endif

#define TRANSFORMS_BATCH_TABLE kBatchKernelsAvx512
#define TRANSFORMS_BATCH_NAME "avx512"
#define TRANSFORMS_BATCH_ISA avx512
#include "batch_kernels.inc"

#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif

#endif  // TRANSFORMS_BATCH_X86
