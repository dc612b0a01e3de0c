// One quaternion applied to N vectors, N = 1 ... 65,536: is the matrix worth
// building, and from which N? Items are vectors. Every path pays for what it
// needs per call: the matrix paths build the matrix inside the timed loop (once
// per N vectors), because that is the cost the crossover weighs.
//
// The quaternion is passed through DoNotOptimize each iteration, so an inlined
// path (Eigen, the plain loop) cannot hoist the matrix out of the timed loop.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "bench_data.h"
#include "plain_loops.h"

namespace transforms::bench {
namespace {

// N: dense where the crossover can fall, then powers of two. In bytes per
// vector, the struct of arrays in + out is 48: L1 (48 KiB) holds N ~ 1000,
// L2 (1 MiB) N ~ 20,000; above that the sweep measures L3 bandwidth.
void sweep(benchmark::internal::Benchmark* b) {
  for (int n : {1, 2, 3, 4, 5, 6, 8, 12, 16, 24, 32, 48, 64}) b->Arg(n);
  for (int n = 128; n <= static_cast<int>(kMaxVectors); n *= 2) b->Arg(n);
}

std::size_t vectors_of(const benchmark::State& state) {
  return static_cast<std::size_t>(state.range(0));
}

void finish(benchmark::State& state) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}

Quaternion the_rotation() { return inputs().rotations[0]; }

// --- our scalar functions, one out-of-line call per vector ----------------------------

void BM_RotateVectorPerVector(benchmark::State& state) {
  const std::size_t n = vectors_of(state);
  const auto& v = inputs().vectors;
  std::vector<Vec3> out(n);
  Quaternion q = the_rotation();
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    for (std::size_t i = 0; i < n; ++i) out[i] = rotate_vector(q, v[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state);
}
BENCHMARK(BM_RotateVectorPerVector)->Apply(sweep);

void BM_RotateVectorFastPerVector(benchmark::State& state) {
  const std::size_t n = vectors_of(state);
  const auto& v = inputs().vectors;
  std::vector<Vec3> out(n);
  Quaternion q = the_rotation();
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    for (std::size_t i = 0; i < n; ++i) out[i] = rotate_vector_fast(q, v[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state);
}
BENCHMARK(BM_RotateVectorFastPerVector)->Apply(sweep);

void BM_QuatToMatrixOnceThenRotate(benchmark::State& state) {
  const std::size_t n = vectors_of(state);
  const auto& v = inputs().vectors;
  std::vector<Vec3> out(n);
  Quaternion q = the_rotation();
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    const Mat3 r = quat_to_matrix(q);
    for (std::size_t i = 0; i < n; ++i) out[i] = rotate_by_matrix(r, v[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state);
}
BENCHMARK(BM_QuatToMatrixOnceThenRotate)->Apply(sweep);

// --- MuJoCo, called directly on its own arrays --------------------------------------

struct MujocoVectors {
  std::array<mjtNum, 4> quat;
  std::vector<std::array<mjtNum, 3>> vecs;
};

const MujocoVectors& mujoco_vectors() {
  static const MujocoVectors data = [] {
    MujocoVectors d{to_wxyz(the_rotation()), {}};
    for (const Vec3& v : inputs().vectors) d.vecs.push_back(v.to_array());
    return d;
  }();
  return data;
}

void BM_MjuRotVecQuatPerVector(benchmark::State& state) {
  const std::size_t n = vectors_of(state);
  const auto& in = mujoco_vectors();
  std::array<mjtNum, 4> quat = in.quat;
  std::vector<std::array<mjtNum, 3>> out(n);
  for (auto _ : state) {
    benchmark::DoNotOptimize(quat);
    for (std::size_t i = 0; i < n; ++i)
      mju_rotVecQuat(out[i].data(), in.vecs[i].data(), quat.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state);
}
BENCHMARK(BM_MjuRotVecQuatPerVector)->Apply(sweep);

void BM_MjuQuat2MatOnceThenRotVecMat(benchmark::State& state) {
  const std::size_t n = vectors_of(state);
  const auto& in = mujoco_vectors();
  std::array<mjtNum, 4> quat = in.quat;
  std::vector<std::array<mjtNum, 3>> out(n);
  for (auto _ : state) {
    benchmark::DoNotOptimize(quat);
    mjtNum mat[9];
    mju_quat2Mat(mat, quat.data());
    for (std::size_t i = 0; i < n; ++i) mju_rotVecMat(out[i].data(), in.vecs[i].data(), mat);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state);
}
BENCHMARK(BM_MjuQuat2MatOnceThenRotVecMat)->Apply(sweep);

// --- Eigen: a 3 x N matrix (column major: x, y, z of each vector adjacent) -----------

Eigen::Matrix3Xd eigen_vectors(std::size_t n) {
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& v = inputs().vectors[i];
    m.col(static_cast<Eigen::Index>(i)) << v.x, v.y, v.z;
  }
  return m;
}

Eigen::Quaterniond eigen_rotation() {
  const Quaternion q = the_rotation();
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z);  // scalar-first constructor
}

// The baseline: R * V, Eigen's general matrix product.
void BM_EigenMatrixProduct(benchmark::State& state) {
  const Eigen::Matrix3Xd v = eigen_vectors(vectors_of(state));
  Eigen::Matrix3Xd out =
      Eigen::Matrix3Xd::Zero(3, v.cols());  // touched here, not in the first timed iteration
  Eigen::Quaterniond q = eigen_rotation();
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    const Eigen::Matrix3d r = q.toRotationMatrix();
    out.noalias() = r * v;
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state);
}
BENCHMARK(BM_EigenMatrixProduct)->Apply(sweep);

// Eigen's coefficient-wise product, which suits a 3 x 3 left factor better
// than its general product; reported so that Eigen's best is on the table.
void BM_EigenLazyProduct(benchmark::State& state) {
  const Eigen::Matrix3Xd v = eigen_vectors(vectors_of(state));
  Eigen::Matrix3Xd out =
      Eigen::Matrix3Xd::Zero(3, v.cols());  // touched here, not in the first timed iteration
  Eigen::Quaterniond q = eigen_rotation();
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    const Eigen::Matrix3d r = q.toRotationMatrix();
    out.noalias() = r.lazyProduct(v);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state);
}
BENCHMARK(BM_EigenLazyProduct)->Apply(sweep);

// --- the reference: a plain struct-of-arrays loop, inline ---------------------------

void BM_PlainSoaLoop(benchmark::State& state) {
  const std::size_t n = vectors_of(state);
  const Vec3Arrays v = vectors_soa(n);
  Vec3Arrays out(n);
  const auto in = v.view();
  const auto o = out.view();
  Quaternion q = the_rotation();
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    plain_matrix_loop(quat_to_matrix(q), n, in.x.data(), in.y.data(), in.z.data(), o.x.data(),
                      o.y.data(), o.z.data());
    benchmark::DoNotOptimize(o.x.data());
    benchmark::ClobberMemory();
  }
  finish(state);
}
BENCHMARK(BM_PlainSoaLoop)->Apply(sweep);

// The same loop compiled with -march=native (plain_native.cc), in every build:
// the "plain native SoA loop".
void BM_PlainSoaLoopNative(benchmark::State& state) {
  const std::size_t n = vectors_of(state);
  const Vec3Arrays v = vectors_soa(n);
  Vec3Arrays out(n);
  const auto in = v.view();
  const auto o = out.view();
  Quaternion q = the_rotation();
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    plain_matrix_loop<kNative>(quat_to_matrix(q), n, in.x.data(), in.y.data(), in.z.data(),
                               o.x.data(), o.y.data(), o.z.data());
    benchmark::DoNotOptimize(o.x.data());
    benchmark::ClobberMemory();
  }
  finish(state);
}
BENCHMARK(BM_PlainSoaLoopNative)->Apply(sweep);

// --- our batch API -----------------------------------------------------------------

template <BatchMethod kMethod>
void rotate_vectors_soa(benchmark::State& state) {
  const std::size_t n = vectors_of(state);
  const Vec3Arrays v = vectors_soa(n);
  Vec3Arrays out(n);
  const Vec3ArraysConstView in_view = v.view();
  const Vec3ArraysView out_view = out.view();
  Quaternion q = the_rotation();
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    rotate_vectors(q, in_view, out_view, kMethod);
    benchmark::DoNotOptimize(out_view.x.data());
    benchmark::ClobberMemory();
  }
  finish(state);
}

template <BatchMethod kMethod>
void rotate_vectors_aos(benchmark::State& state) {
  const std::size_t n = vectors_of(state);
  const std::span<const Vec3> v(inputs().vectors.data(), n);
  std::vector<Vec3> out(n);
  Quaternion q = the_rotation();
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    rotate_vectors(q, v, out, kMethod);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  finish(state);
}

void BM_RotateVectorsSoa(benchmark::State& state) { rotate_vectors_soa<BatchMethod::kAuto>(state); }
void BM_RotateVectorsSoaSandwich(benchmark::State& state) {
  rotate_vectors_soa<BatchMethod::kSandwich>(state);
}
void BM_RotateVectorsSoaMatrix(benchmark::State& state) {
  rotate_vectors_soa<BatchMethod::kMatrix>(state);
}
void BM_RotateVectorsAos(benchmark::State& state) { rotate_vectors_aos<BatchMethod::kAuto>(state); }
void BM_RotateVectorsAosSandwich(benchmark::State& state) {
  rotate_vectors_aos<BatchMethod::kSandwich>(state);
}
void BM_RotateVectorsAosMatrix(benchmark::State& state) {
  rotate_vectors_aos<BatchMethod::kMatrix>(state);
}
BENCHMARK(BM_RotateVectorsSoa)->Apply(sweep);
BENCHMARK(BM_RotateVectorsSoaSandwich)->Apply(sweep);
BENCHMARK(BM_RotateVectorsSoaMatrix)->Apply(sweep);
BENCHMARK(BM_RotateVectorsAos)->Apply(sweep);
BENCHMARK(BM_RotateVectorsAosSandwich)->Apply(sweep);
BENCHMARK(BM_RotateVectorsAosMatrix)->Apply(sweep);

// kAuto with each batch kernel this CPU runs, forced (BM_RotateVectorsSoa_<kernel>):
// what the run-time dispatch chose between. The dispatched one is in the JSON
// context ("batch_kernel").
void rotate_vectors_soa_with(benchmark::State& state, BatchKernel kernel) {
  set_batch_kernel(kernel);
  rotate_vectors_soa<BatchMethod::kAuto>(state);
  set_batch_kernel(BatchKernel::kAuto);
}

const bool kPerKernelRegistered = [] {
  for (BatchKernel k : {BatchKernel::kSse2, BatchKernel::kAvx2, BatchKernel::kAvx512}) {
    if (!batch_kernel_supported(k)) continue;
    benchmark::RegisterBenchmark(
        (std::string("BM_RotateVectorsSoa_") + batch_kernel_name(k)).c_str(),
        rotate_vectors_soa_with, k)
        ->Arg(16)
        ->Arg(256)
        ->Arg(4096);
  }
  return true;
}();

}  // namespace
}  // namespace transforms::bench
