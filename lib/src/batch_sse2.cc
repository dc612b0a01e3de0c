// The baseline batch kernels: compiled with the build's own flags, so SSE2
// (no FMA) in the default x86-64 build, and whatever -march says otherwise.
// Always available; the fallback of the dispatch in batch.cc.
#include "batch_kernels.h"

#define TRANSFORMS_BATCH_TABLE kBatchKernelsBaseline
#define TRANSFORMS_BATCH_NAME "sse2"
#define TRANSFORMS_BATCH_ISA baseline
#include "batch_kernels.inc"
