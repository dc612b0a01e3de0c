// One quaternion per vector: a stream of different rotations, each applied to
// its own vector. Items are (rotation, vector) pairs. Two stream lengths:
// 256 pairs (every layout's inputs and outputs, <= 25 KiB, sit in the 48 KiB
// L1 data cache: arithmetic and call overhead) and 4096 pairs (<= 400 KiB, in
// the 1 MiB L2: the cache bandwidth starts to show).
//
// Our functions are called out of line (lib/src), as a user calls them; MuJoCo's
// come from the installed libmujoco (Debian's build, never -march=native);
// Eigen's are header templates, inlined into this file with its flags.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "bench_data.h"
#include "plain_loops.h"
#include "timed_loop.h"

namespace transforms::bench {
namespace {

void stream_lengths(benchmark::internal::Benchmark* b) {
  b->Arg(256)->Arg(static_cast<int>(kMaxPairs));
}

// --- our scalar functions, one out-of-line call per pair ------------------------------

// out[i] = rotate(rotation i, vector i) over the first n pairs.
template <class Rotate>
void our_pairs(benchmark::State& state, Rotate rotate) {
  const std::size_t n = items_of(state);
  const auto& in = inputs();
  std::vector<Vec3> out(n);
  timed_passes(state, out.data(), [&] {
    for (std::size_t i = 0; i < n; ++i) out[i] = rotate(in.rotations[i], in.vectors[i]);
  });
}

// The chapter's sandwich: q (0, v) q*, two Hamilton products.
void BM_RotateVector(benchmark::State& state) {
  our_pairs(state, [](const Quaternion& q, const Vec3& v) { return rotate_vector(q, v); });
}
BENCHMARK(BM_RotateVector)->Apply(stream_lengths);

// Two cross products: v + 2 u x (u x v + w v).
void BM_RotateVectorFast(benchmark::State& state) {
  our_pairs(state, [](const Quaternion& q, const Vec3& v) { return rotate_vector_fast(q, v); });
}
BENCHMARK(BM_RotateVectorFast)->Apply(stream_lengths);

// A matrix built for each vector, used once.
void BM_QuatToMatrixThenRotate(benchmark::State& state) {
  our_pairs(state, [](const Quaternion& q, const Vec3& v) {
    return rotate_by_matrix(quat_to_matrix(q), v);
  });
}
BENCHMARK(BM_QuatToMatrixThenRotate)->Apply(stream_lengths);

// --- MuJoCo, called directly on its own arrays (mujoco_inputs) ----------------------

// rotate(res, vec, quat) for each of the first n pairs, res MuJoCo's output argument.
template <class Rotate>
void mujoco_pairs(benchmark::State& state, Rotate rotate) {
  const std::size_t n = items_of(state);
  const auto& in = mujoco_inputs();
  std::vector<std::array<mjtNum, 3>> out(n);
  timed_passes(state, out.data(), [&] {
    for (std::size_t i = 0; i < n; ++i)
      rotate(out[i].data(), in.vecs[i].data(), in.quats[i].data());
  });
}

void BM_MjuRotVecQuat(benchmark::State& state) {
  mujoco_pairs(state, [](mjtNum* res, const mjtNum* vec, const mjtNum* quat) {
    mju_rotVecQuat(res, vec, quat);
  });
}
BENCHMARK(BM_MjuRotVecQuat)->Apply(stream_lengths);

void BM_MjuQuat2MatRotVecMat(benchmark::State& state) {
  mujoco_pairs(state, [](mjtNum* res, const mjtNum* vec, const mjtNum* quat) {
    mjtNum mat[9];
    mju_quat2Mat(mat, quat);
    mju_rotVecMat(res, vec, mat);
  });
}
BENCHMARK(BM_MjuQuat2MatRotVecMat)->Apply(stream_lengths);

// --- Eigen: Quaterniond's (w, x, y, z) constructor is scalar first; it stores
// [x, y, z, w], which is why nothing here copies coeffs() by position -----------------
struct EigenInputs {
  std::vector<Eigen::Quaterniond> quats;
  std::vector<Eigen::Vector3d> vecs;
};

const EigenInputs& eigen_inputs() {
  static const EigenInputs data = [] {
    EigenInputs d;
    for (std::size_t i = 0; i < kMaxPairs; ++i) {
      const Quaternion& q = inputs().rotations[i];
      const Vec3& v = inputs().vectors[i];
      d.quats.emplace_back(q.w, q.x, q.y, q.z);
      d.vecs.emplace_back(v.x, v.y, v.z);
    }
    return d;
  }();
  return data;
}

// out[i] = rotate(quaternion i, vector i) over the first n pairs.
template <class Rotate>
void eigen_pairs(benchmark::State& state, Rotate rotate) {
  const std::size_t n = items_of(state);
  const auto& in = eigen_inputs();
  std::vector<Eigen::Vector3d> out(n,
                                   Eigen::Vector3d::Zero());  // Vector3d() leaves memory untouched
  timed_passes(state, out.data(), [&] {
    for (std::size_t i = 0; i < n; ++i) out[i] = rotate(in.quats[i], in.vecs[i]);
  });
}

void BM_EigenQuatTimesVec(benchmark::State& state) {
  eigen_pairs(state, [](const Eigen::Quaterniond& q, const Eigen::Vector3d& v) {
    return Eigen::Vector3d(q * v);
  });
}
BENCHMARK(BM_EigenQuatTimesVec)->Apply(stream_lengths);

void BM_EigenToRotationMatrixTimesVec(benchmark::State& state) {
  eigen_pairs(state, [](const Eigen::Quaterniond& q, const Eigen::Vector3d& v) {
    return Eigen::Vector3d(q.toRotationMatrix() * v);
  });
}
BENCHMARK(BM_EigenToRotationMatrixTimesVec)->Apply(stream_lengths);

// --- struct of arrays (the fast layout): our batch API and the plain loop ------------

// pass(q, v, out): one pass over the first n pairs as structs of arrays.
template <class Pass>
void soa_pairs(benchmark::State& state, Pass pass) {
  const std::size_t n = items_of(state);
  const QuaternionArrays q =
      QuaternionArrays::from_quaternions(std::span<const Quaternion>(inputs().rotations.data(), n));
  const Vec3Arrays v = vectors_soa(n);
  Vec3Arrays out(n);
  const QuaternionArraysConstView q_view = q.view();
  const Vec3ArraysConstView v_view = v.view();
  const Vec3ArraysView out_view = out.view();
  timed_passes(state, out_view.x.data(), [&] { pass(q_view, v_view, out_view); });
}

// Our batch API.
void BM_RotatePairsSoa(benchmark::State& state) {
  soa_pairs(state, [](const QuaternionArraysConstView& q, const Vec3ArraysConstView& v,
                      const Vec3ArraysView& out) { rotate_pairs(q, v, out); });
}
BENCHMARK(BM_RotatePairsSoa)->Apply(stream_lengths);

// The same, arrays of Quaternion and Vec3.
void BM_RotatePairsAos(benchmark::State& state) {
  const std::size_t n = items_of(state);
  const std::span<const Quaternion> q(inputs().rotations.data(), n);
  const std::span<const Vec3> v(inputs().vectors.data(), n);
  std::vector<Vec3> out(n);
  timed_passes(state, out.data(), [&] { rotate_pairs(q, v, out); });
}
BENCHMARK(BM_RotatePairsAos)->Apply(stream_lengths);

// The reference: the same arithmetic inline, no call, no checks (kNative: the
// same loop compiled with -march=native, plain_native.cc, in every build).
template <int kBuild>
void plain_pairs(benchmark::State& state) {
  soa_pairs(state, [](const QuaternionArraysConstView& q, const Vec3ArraysConstView& v,
                      const Vec3ArraysView& o) {
    plain_pairs_loop<kBuild>(q.w.size(), q.w.data(), q.x.data(), q.y.data(), q.z.data(), v.x.data(),
                             v.y.data(), v.z.data(), o.x.data(), o.y.data(), o.z.data());
  });
}

void BM_PlainPairsLoopSoa(benchmark::State& state) { plain_pairs<kWithBenchFlags>(state); }
BENCHMARK(BM_PlainPairsLoopSoa)->Apply(stream_lengths);

void BM_PlainPairsLoopSoaNative(benchmark::State& state) { plain_pairs<kNative>(state); }
BENCHMARK(BM_PlainPairsLoopSoaNative)->Apply(stream_lengths);

// rotate_pairs with each batch kernel this CPU runs, forced
// (BM_RotatePairsSoa_<kernel>); BM_RotatePairsSoa is the dispatched one.
void rotate_pairs_soa_with(benchmark::State& state, BatchKernel kernel) {
  set_batch_kernel(kernel);
  BM_RotatePairsSoa(state);
  set_batch_kernel(BatchKernel::kAuto);
}

const bool kPerKernelRegistered = [] {
  for (BatchKernel k : {BatchKernel::kSse2, BatchKernel::kAvx2, BatchKernel::kAvx512}) {
    if (!batch_kernel_supported(k)) continue;
    benchmark::RegisterBenchmark((std::string("BM_RotatePairsSoa_") + batch_kernel_name(k)).c_str(),
                                 rotate_pairs_soa_with, k)
        ->Apply(stream_lengths);
  }
  return true;
}();

}  // namespace
}  // namespace transforms::bench
