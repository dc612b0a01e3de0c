// What the scalar twin benchmarks share (twins_bench.cc: ours and MuJoCo's;
// twins_eigen_bench.cc; twins_glm_bench.cc): the inputs, the timed loop and
// the naming. BM_Twin_<function>_<side>, side one of ours, mju, eigen, glm;
// the report pairs them by <function> and compares ours with the fastest peer.
//
// Each iteration calls the function on kTwinInputs different inputs, made once
// outside the timed loop from the benchmark seed; items are calls. Every side
// gets the same values, each in its own library's types, converted here.
#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>
#include <vector>

#include "bench_data.h"

namespace transforms::bench {

/// Inputs per iteration: 1024 of each (at most 128 KiB of input in any layout
/// here, so L1/L2, never DRAM).
inline constexpr std::size_t kTwinInputs = 1024;

/// Our inputs; each peer's file converts these to its own types.
struct TwinInputs {
  std::vector<Quaternion> q, q2, q_scaled;
  std::vector<Vec3> v, axis, rotation_vector;
  std::vector<double> angle, t;
  std::vector<Mat3> m, m2;
  std::vector<Frame> f;
  std::vector<EulerAngles> zyx;  // intrinsic ZYX angles (yaw, pitch, roll)
};

inline const TwinInputs& twin_inputs() {
  static const TwinInputs data = [] {
    TwinInputs d;
    const auto& in = inputs();
    for (std::size_t i = 0; i < kTwinInputs; ++i) {
      const Quaternion& q = in.rotations[i];
      const Quaternion& q2 = in.rotations[i + kTwinInputs];
      const Vec3& v = in.vectors[i];
      // Not unit (|q| in [0.5, 1.5]): what normalize is for.
      const double s = 1.0 + 0.5 * in.vectors[i + kTwinInputs].x;
      d.q.push_back(q);
      d.q2.push_back(q2);
      d.q_scaled.push_back(Quaternion{s * q.w, s * q.x, s * q.y, s * q.z});
      d.v.push_back(v);
      d.axis.push_back(normalize3(in.vectors[i + kTwinInputs]));
      d.angle.push_back(3.0 * in.vectors[i + 2 * kTwinInputs].y);
      d.rotation_vector.push_back(3.0 * in.vectors[i + 2 * kTwinInputs]);
      d.t.push_back(0.5 + 0.5 * in.vectors[i + 2 * kTwinInputs].z);  // in [0, 1]
      d.m.push_back(quat_to_matrix(q));
      d.m2.push_back(quat_to_matrix(q2));
      d.f.emplace_back(q, v);
      const Vec3& a = in.vectors[i + 3 * kTwinInputs];
      d.zyx.push_back(EulerAngles{3.0 * a.x, 1.5 * a.y, 3.0 * a.z});
    }
    return d;
  }();
  return data;
}

/// The next input's index: the second operand of a binary function on frames.
inline std::size_t next_of(std::size_t i) { return (i + 1) % kTwinInputs; }

/// Runs `call(i)` for every input each iteration; `out` is what it writes.
template <class Out, class Call>
void twin_loop(benchmark::State& state, std::vector<Out>& out, Call call) {
  for (auto _ : state) {
    for (std::size_t i = 0; i < kTwinInputs; ++i) call(i);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(kTwinInputs));
}

}  // namespace transforms::bench

// One side of a twin: BM_Twin_<name>_<side>, a statement `call` using `d` (the
// side's inputs, from `inputs_of()`), `o` (the output array of Out) and `i`.
#define TRANSFORMS_TWIN_SIDE(name, side, inputs_of, Out, call)        \
  void BM_Twin_##name##_##side(benchmark::State& state) {             \
    const auto& d = inputs_of();                                      \
    std::vector<Out> o(kTwinInputs);                                  \
    ::transforms::bench::twin_loop(state, o, [&](std::size_t i) { call; }); \
  }                                                                   \
  BENCHMARK(BM_Twin_##name##_##side)

// Our result (or a peer's) constructed in its slot (guaranteed copy elision),
// as MuJoCo writes its result into the caller's array: `o[i] = f(...)` would
// add a copy of the returned struct that a caller who declares
// `const Vec3 r = f(...)` does not pay (measured: up to 20% on the 72-byte Mat3).
#define TRANSFORMS_PLACE(slot, value) \
  ::new (static_cast<void*>(&(slot))) std::remove_reference_t<decltype(slot)>(value)
