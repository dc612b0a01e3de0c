// Every scalar function that has an mju_* twin (the list in
// differential/adapter/include/transforms_mujoco/mujoco_adapter.h), against
// that twin, per call: BM_Twin_<ours>_ours and BM_Twin_<ours>_mju. Each
// iteration calls the function on kTwinInputs different inputs, made once
// outside the timed loop from the benchmark seed; items are calls.
//
// Ours are called as a user calls them (out of line, from the library; the
// inline ones from vector.h as the header defines them), on our types;
// MuJoCo's directly on mjtNum arrays, in its own (output first) shape, not
// through the differential adapter, so that no copy is charged to either side.
// Where MuJoCo works in place (mju_normalize4, mju_normalize3,
// mju_quatIntegrate), its loop first copies the input into the output, as a
// caller who keeps the input must.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <array>
#include <new>
#include <type_traits>
#include <vector>

#include "bench_data.h"

namespace transforms::bench {
namespace {

/// Inputs per iteration: 1024 of each (at most 96 KiB of input in any layout
/// here, so L1/L2, never DRAM).
constexpr std::size_t kTwinInputs = 1024;

using MjQuat = std::array<mjtNum, 4>;
using MjVec = std::array<mjtNum, 3>;
using MjMat = std::array<mjtNum, 9>;

struct TwinInputs {
  // Ours.
  std::vector<Quaternion> q, q2, q_scaled;
  std::vector<Vec3> v, axis;
  std::vector<double> angle;
  std::vector<Mat3> m, m2;
  std::vector<Frame> f;
  // MuJoCo's, the same values.
  std::vector<MjQuat> mq, mq2, mq_scaled;
  std::vector<MjVec> mv, maxis;
  std::vector<MjMat> mm, mm2;
};

const TwinInputs& twin_inputs() {
  static const TwinInputs data = [] {
    TwinInputs d;
    const auto& in = inputs();
    for (std::size_t i = 0; i < kTwinInputs; ++i) {
      const Quaternion& q = in.rotations[i];
      const Quaternion& q2 = in.rotations[i + kTwinInputs];
      const Vec3& v = in.vectors[i];
      // Not unit (|q| in [0.5, 1.5]): what normalize is for.
      const double s = 1.0 + 0.5 * in.vectors[i + kTwinInputs].x;
      const Quaternion scaled{s * q.w, s * q.x, s * q.y, s * q.z};
      d.q.push_back(q);
      d.q2.push_back(q2);
      d.q_scaled.push_back(scaled);
      d.v.push_back(v);
      d.axis.push_back(normalize3(in.vectors[i + kTwinInputs]));
      d.angle.push_back(3.0 * in.vectors[i + 2 * kTwinInputs].y);
      d.m.push_back(quat_to_matrix(q));
      d.m2.push_back(quat_to_matrix(q2));
      d.f.emplace_back(q, v);
      d.mq.push_back(to_wxyz(q));
      d.mq2.push_back(to_wxyz(q2));
      d.mq_scaled.push_back(to_wxyz(scaled));
      d.mv.push_back(v.to_array());
      d.maxis.push_back(d.axis.back().to_array());
      d.mm.push_back(d.m.back().row_major());
      d.mm2.push_back(d.m2.back().row_major());
    }
    return d;
  }();
  return data;
}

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

// One pair of benchmarks: BM_Twin_<name>_ours and BM_Twin_<name>_mju, each a
// statement using `d` (the inputs), `o` (the output array) and `i`.
#define TWIN(name, OurOut, our_call, MjOut, mj_call)       \
  void BM_Twin_##name##_ours(benchmark::State& state) {    \
    const TwinInputs& d = twin_inputs();                   \
    std::vector<OurOut> o(kTwinInputs);                    \
    twin_loop(state, o, [&](std::size_t i) { our_call; }); \
  }                                                        \
  BENCHMARK(BM_Twin_##name##_ours);                        \
  void BM_Twin_##name##_mju(benchmark::State& state) {     \
    const TwinInputs& d = twin_inputs();                   \
    std::vector<MjOut> o(kTwinInputs);                     \
    twin_loop(state, o, [&](std::size_t i) { mj_call; });  \
  }                                                        \
  BENCHMARK(BM_Twin_##name##_mju)

// Our result constructed in its slot (guaranteed copy elision), as MuJoCo
// writes its result into the caller's array: `o[i] = f(...)` would add a copy
// of the returned struct that a caller who declares `const Vec3 r = f(...)`
// does not pay (measured: up to 20% on the 72-byte Mat3).
#define PLACE(slot, value) \
  ::new (static_cast<void*>(&(slot))) std::remove_reference_t<decltype(slot)>(value)

struct MjPose {
  MjVec pos;
  MjQuat quat;
};

// --- quaternion.h -----------------------------------------------------------------
TWIN(quat_multiply, Quaternion, PLACE(o[i], quat_multiply(d.q[i], d.q2[i])), MjQuat,
     mju_mulQuat(o[i].data(), d.mq[i].data(), d.mq2[i].data()));
TWIN(quat_conjugate, Quaternion, PLACE(o[i], quat_conjugate(d.q[i])), MjQuat,
     mju_negQuat(o[i].data(), d.mq[i].data()));
TWIN(normalize, Quaternion, PLACE(o[i], normalize(d.q_scaled[i])), MjQuat,
     (o[i] = d.mq_scaled[i], mju_normalize4(o[i].data())));
TWIN(quat_norm, double, o[i] = quat_norm(d.q_scaled[i]), double,
     o[i] = mju_norm(d.mq_scaled[i].data(), 4));
TWIN(quat_dot, double, o[i] = quat_dot(d.q[i], d.q2[i]), double,
     o[i] = mju_dot(d.mq[i].data(), d.mq2[i].data(), 4));

// --- rotation.h -------------------------------------------------------------------
TWIN(quat_to_matrix, Mat3, PLACE(o[i], quat_to_matrix(d.q[i])), MjMat,
     mju_quat2Mat(o[i].data(), d.mq[i].data()));
TWIN(matrix_to_quat, Quaternion, PLACE(o[i], matrix_to_quat(d.m[i])), MjQuat,
     mju_mat2Quat(o[i].data(), d.mm[i].data()));
TWIN(rotate_vector, Vec3, PLACE(o[i], rotate_vector(d.q[i], d.v[i])), MjVec,
     mju_rotVecQuat(o[i].data(), d.mv[i].data(), d.mq[i].data()));
TWIN(rotate_vector_fast, Vec3, PLACE(o[i], rotate_vector_fast(d.q[i], d.v[i])), MjVec,
     mju_rotVecQuat(o[i].data(), d.mv[i].data(), d.mq[i].data()));
TWIN(rotate_by_matrix, Vec3, PLACE(o[i], rotate_by_matrix(d.m[i], d.v[i])), MjVec,
     mju_rotVecMat(o[i].data(), d.mv[i].data(), d.mm[i].data()));
TWIN(rotate_by_matrix_transpose, Vec3, PLACE(o[i], rotate_by_matrix_transpose(d.m[i], d.v[i])),
     MjVec, mju_rotVecMatT(o[i].data(), d.mv[i].data(), d.mm[i].data()));
TWIN(axis_angle_to_quat, Quaternion, PLACE(o[i], axis_angle_to_quat(d.axis[i], d.angle[i])), MjQuat,
     mju_axisAngle2Quat(o[i].data(), d.maxis[i].data(), d.angle[i]));
TWIN(quat_z_to_vec, Quaternion, PLACE(o[i], quat_z_to_vec(d.v[i])), MjQuat,
     mju_quatZ2Vec(o[i].data(), d.mv[i].data()));

// --- kinematics.h -----------------------------------------------------------------
TWIN(mul_quat_axis, Quaternion, PLACE(o[i], mul_quat_axis(d.q[i], d.v[i])), MjQuat,
     mju_mulQuatAxis(o[i].data(), d.mq[i].data(), d.mv[i].data()));
TWIN(deriv_quat, Quaternion, PLACE(o[i], deriv_quat(d.q[i], d.v[i])), MjQuat,
     mju_derivQuat(o[i].data(), d.mq[i].data(), d.mv[i].data()));
TWIN(quat_to_vel, Vec3, PLACE(o[i], quat_to_vel(d.q[i], 0.01)), MjVec,
     mju_quat2Vel(o[i].data(), d.mq[i].data(), 0.01));
TWIN(sub_quat, Vec3, PLACE(o[i], sub_quat(d.q[i], d.q2[i])), MjVec,
     mju_subQuat(o[i].data(), d.mq[i].data(), d.mq2[i].data()));
TWIN(quat_integrate, Quaternion, PLACE(o[i], quat_integrate(d.q[i], d.v[i], 0.01)), MjQuat,
     (o[i] = d.mq[i], mju_quatIntegrate(o[i].data(), d.mv[i].data(), 0.01)));

// --- vector.h ---------------------------------------------------------------------
TWIN(norm, double, o[i] = norm(d.v[i]), double, o[i] = mju_norm3(d.mv[i].data()));
TWIN(normalize3, Vec3, PLACE(o[i], normalize3(d.v[i])), MjVec,
     (o[i] = d.mv[i], mju_normalize3(o[i].data())));
TWIN(dot, double, o[i] = dot(d.v[i], d.axis[i]), double,
     o[i] = mju_dot3(d.mv[i].data(), d.maxis[i].data()));
TWIN(cross, Vec3, PLACE(o[i], cross(d.v[i], d.axis[i])), MjVec,
     mju_cross(o[i].data(), d.mv[i].data(), d.maxis[i].data()));
TWIN(mat3_product, Mat3, PLACE(o[i], d.m[i] * d.m2[i]), MjMat,
     mju_mulMatMat(o[i].data(), d.mm[i].data(), d.mm2[i].data(), 3, 3, 3));
TWIN(transpose, Mat3, PLACE(o[i], transpose(d.m[i])), MjMat,
     mju_transpose(o[i].data(), d.mm[i].data(), 3, 3));

// --- frame.h ----------------------------------------------------------------------
TWIN(frame_transform_point, Vec3, PLACE(o[i], d.f[i].transform_point(d.v[i])), MjVec,
     mju_trnVecPose(o[i].data(), d.mv[i].data(), d.mq[i].data(), d.mv[i].data()));
TWIN(frame_transform_vector, Vec3, PLACE(o[i], d.f[i].transform_vector(d.v[i])), MjVec,
     mju_rotVecQuat(o[i].data(), d.mv[i].data(), d.mq[i].data()));
TWIN(frame_compose, Frame, PLACE(o[i], d.f[i].compose(d.f[(i + 1) % kTwinInputs])), MjPose,
     mju_mulPose(o[i].pos.data(), o[i].quat.data(), d.mv[i].data(), d.mq[i].data(),
                 d.mv[(i + 1) % kTwinInputs].data(), d.mq[(i + 1) % kTwinInputs].data()));
TWIN(frame_inverse, Frame, PLACE(o[i], d.f[i].inverse()), MjPose,
     mju_negPose(o[i].pos.data(), o[i].quat.data(), d.mv[i].data(), d.mq[i].data()));

#undef TWIN
#undef PLACE

}  // namespace
}  // namespace transforms::bench
