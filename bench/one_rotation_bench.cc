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
#include "timed_loop.h"

namespace transforms::bench {
namespace {

// N: dense where the crossover can fall, then powers of two. In bytes per
// vector, the struct of arrays in + out is 48: L1 (48 KiB) holds N ~ 1000,
// L2 (1 MiB) N ~ 20,000; above that the sweep measures L3 bandwidth.
void sweep(benchmark::internal::Benchmark* b) {
  for (int n : {1, 2, 3, 4, 5, 6, 8, 12, 16, 24, 32, 48, 64}) b->Arg(n);
  for (int n = 128; n <= static_cast<int>(kMaxVectors); n *= 2) b->Arg(n);
}

Quaternion the_rotation() { return inputs().rotations[0]; }

// Each pass begins with the rotation through DoNotOptimize, so that an inlined
// path cannot hoist what it builds from it (the matrix) out of the timed loop.

// --- our scalar functions, one out-of-line call per vector ----------------------------

// pass(q, vectors, out, n): one pass over the first n vectors with our rotation q.
template <class Pass>
void our_vectors(benchmark::State& state, Pass pass) {
  const std::size_t n = items_of(state);
  const auto& v = inputs().vectors;
  std::vector<Vec3> out(n);
  Quaternion q = the_rotation();
  timed_passes(state, out.data(), [&] {
    benchmark::DoNotOptimize(q);
    pass(q, v, out, n);
  });
}

void BM_RotateVectorPerVector(benchmark::State& state) {
  our_vectors(state, [](const Quaternion& q, const std::vector<Vec3>& v, std::vector<Vec3>& out,
                        std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) out[i] = rotate_vector(q, v[i]);
  });
}
BENCHMARK(BM_RotateVectorPerVector)->Apply(sweep);

void BM_RotateVectorFastPerVector(benchmark::State& state) {
  our_vectors(state, [](const Quaternion& q, const std::vector<Vec3>& v, std::vector<Vec3>& out,
                        std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) out[i] = rotate_vector_fast(q, v[i]);
  });
}
BENCHMARK(BM_RotateVectorFastPerVector)->Apply(sweep);

void BM_QuatToMatrixOnceThenRotate(benchmark::State& state) {
  our_vectors(state, [](const Quaternion& q, const std::vector<Vec3>& v, std::vector<Vec3>& out,
                        std::size_t n) {
    const Mat3 r = quat_to_matrix(q);
    for (std::size_t i = 0; i < n; ++i) out[i] = rotate_by_matrix(r, v[i]);
  });
}
BENCHMARK(BM_QuatToMatrixOnceThenRotate)->Apply(sweep);

// --- MuJoCo, called directly on its own arrays (mujoco_inputs) ----------------------

// pass(quat, vectors, out, n): one pass over the first n vectors with MuJoCo's quat.
template <class Pass>
void mujoco_vectors_pass(benchmark::State& state, Pass pass) {
  const std::size_t n = items_of(state);
  const auto& in = mujoco_inputs();
  std::array<mjtNum, 4> quat = in.quats[0];  // the_rotation()
  std::vector<std::array<mjtNum, 3>> out(n);
  timed_passes(state, out.data(), [&] {
    benchmark::DoNotOptimize(quat);
    pass(quat.data(), in.vecs, out, n);
  });
}

using MjVectors = std::vector<std::array<mjtNum, 3>>;

void BM_MjuRotVecQuatPerVector(benchmark::State& state) {
  mujoco_vectors_pass(state,
                      [](const mjtNum* quat, const MjVectors& v, MjVectors& out, std::size_t n) {
                        for (std::size_t i = 0; i < n; ++i)
                          mju_rotVecQuat(out[i].data(), v[i].data(), quat);
                      });
}
BENCHMARK(BM_MjuRotVecQuatPerVector)->Apply(sweep);

void BM_MjuQuat2MatOnceThenRotVecMat(benchmark::State& state) {
  mujoco_vectors_pass(state,
                      [](const mjtNum* quat, const MjVectors& v, MjVectors& out, std::size_t n) {
                        mjtNum mat[9];
                        mju_quat2Mat(mat, quat);
                        for (std::size_t i = 0; i < n; ++i)
                          mju_rotVecMat(out[i].data(), v[i].data(), mat);
                      });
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

// out = product(R, V) each pass, R built from the quaternion in the pass.
template <class Product>
void eigen_product(benchmark::State& state, Product product) {
  const Eigen::Matrix3Xd v = eigen_vectors(items_of(state));
  Eigen::Matrix3Xd out =
      Eigen::Matrix3Xd::Zero(3, v.cols());  // touched here, not in the first timed iteration
  const Quaternion ours = the_rotation();
  Eigen::Quaterniond q(ours.w, ours.x, ours.y, ours.z);  // scalar-first constructor
  timed_passes(state, out.data(), [&] {
    benchmark::DoNotOptimize(q);
    const Eigen::Matrix3d r = q.toRotationMatrix();
    product(r, v, out);
  });
}

// The baseline: R * V, Eigen's general matrix product.
void BM_EigenMatrixProduct(benchmark::State& state) {
  eigen_product(state, [](const Eigen::Matrix3d& r, const Eigen::Matrix3Xd& v,
                          Eigen::Matrix3Xd& out) { out.noalias() = r * v; });
}
BENCHMARK(BM_EigenMatrixProduct)->Apply(sweep);

// Eigen's coefficient-wise product, which suits a 3 x 3 left factor better
// than its general product; reported so that Eigen's best is on the table.
void BM_EigenLazyProduct(benchmark::State& state) {
  eigen_product(state, [](const Eigen::Matrix3d& r, const Eigen::Matrix3Xd& v,
                          Eigen::Matrix3Xd& out) { out.noalias() = r.lazyProduct(v); });
}
BENCHMARK(BM_EigenLazyProduct)->Apply(sweep);

// --- struct of arrays: the plain loop and our batch API ------------------------------

// pass(q, in, out): one pass over the first n vectors as a struct of arrays.
template <class Pass>
void soa_vectors(benchmark::State& state, Pass pass) {
  const std::size_t n = items_of(state);
  const Vec3Arrays v = vectors_soa(n);
  Vec3Arrays out(n);
  const Vec3ArraysConstView in_view = v.view();
  const Vec3ArraysView out_view = out.view();
  Quaternion q = the_rotation();
  timed_passes(state, out_view.x.data(), [&] {
    benchmark::DoNotOptimize(q);
    pass(q, in_view, out_view);
  });
}

// The reference: a plain loop, no call, no checks (kNative: the same loop
// compiled with -march=native, plain_native.cc, in every build: the issue's
// "plain native SoA loop").
template <int kBuild>
void plain_vectors(benchmark::State& state) {
  soa_vectors(state,
              [](const Quaternion& q, const Vec3ArraysConstView& in, const Vec3ArraysView& o) {
                plain_matrix_loop<kBuild>(quat_to_matrix(q), in.x.size(), in.x.data(), in.y.data(),
                                          in.z.data(), o.x.data(), o.y.data(), o.z.data());
              });
}

void BM_PlainSoaLoop(benchmark::State& state) { plain_vectors<kWithBenchFlags>(state); }
BENCHMARK(BM_PlainSoaLoop)->Apply(sweep);

void BM_PlainSoaLoopNative(benchmark::State& state) { plain_vectors<kNative>(state); }
BENCHMARK(BM_PlainSoaLoopNative)->Apply(sweep);

// Our batch API.
template <BatchMethod kMethod>
void rotate_vectors_soa(benchmark::State& state) {
  soa_vectors(state, [](const Quaternion& q, const Vec3ArraysConstView& in,
                        const Vec3ArraysView& out) { rotate_vectors(q, in, out, kMethod); });
}

template <BatchMethod kMethod>
void rotate_vectors_aos(benchmark::State& state) {
  const std::size_t n = items_of(state);
  const std::span<const Vec3> v(inputs().vectors.data(), n);
  std::vector<Vec3> out(n);
  Quaternion q = the_rotation();
  timed_passes(state, out.data(), [&] {
    benchmark::DoNotOptimize(q);
    rotate_vectors(q, v, out, kMethod);
  });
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
