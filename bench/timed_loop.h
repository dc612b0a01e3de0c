// The timed loop the per-pair and one-rotation benchmarks share (MuJoCo's
// benchmark shape: set-up outside the loop, DoNotOptimize, SetItemsProcessed).
#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>

namespace transforms::bench {

/// The run's item count, its argument: pairs, or vectors.
inline std::size_t items_of(const benchmark::State& state) {
  return static_cast<std::size_t>(state.range(0));
}

/// Runs `pass` (one pass over the items, writing the output at `out`) every
/// iteration, then makes the output observable (DoNotOptimize, ClobberMemory),
/// so nothing is hoisted out of the timed loop or thrown away. Items
/// processed: iterations x the argument.
template <class Pass>
void timed_passes(benchmark::State& state, const void* out, Pass pass) {
  for (auto _ : state) {
    pass();
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}

}  // namespace transforms::bench
