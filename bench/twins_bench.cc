// Every scalar function: ours (BM_Twin_<function>_ours), and where MuJoCo has
// a twin (the list in differential/adapter/include/transforms_mujoco/
// mujoco_adapter.h) MuJoCo's (BM_Twin_<function>_mju). The Eigen and glm
// twins are in twins_eigen_bench.cc and twins_glm_bench.cc; the inputs, the
// loop and the naming in twins.h.
//
// Ours are called as a user calls them (out of line, from the library; the
// inline ones from vector.h as the header defines them), on our types;
// MuJoCo's directly on mjtNum arrays, in its own (output first) shape, not
// through the differential adapter, so that no copy is charged to either side.
// Where MuJoCo works in place (mju_normalize4, mju_normalize3,
// mju_quatIntegrate), its loop first copies the input into the output, as a
// caller who keeps the input must.
#include <mujoco/mujoco.h>

#include <array>
#include <vector>

#include "twins.h"

namespace transforms::bench {
namespace {

using MjQuat = std::array<mjtNum, 4>;
using MjVec = std::array<mjtNum, 3>;
using MjMat = std::array<mjtNum, 9>;

/// twin_inputs() in MuJoCo's arrays, the same values.
struct MjInputs {
  std::vector<MjQuat> q, q2, q_scaled;
  std::vector<MjVec> v, axis;
  std::vector<MjMat> m, m2;
  std::vector<mjtNum> angle;
};

const MjInputs& mj_inputs() {
  static const MjInputs data = [] {
    MjInputs d;
    const TwinInputs& in = twin_inputs();
    for (std::size_t i = 0; i < kTwinInputs; ++i) {
      d.q.push_back(to_wxyz(in.q[i]));
      d.q2.push_back(to_wxyz(in.q2[i]));
      d.q_scaled.push_back(to_wxyz(in.q_scaled[i]));
      d.v.push_back(in.v[i].to_array());
      d.axis.push_back(in.axis[i].to_array());
      d.m.push_back(in.m[i].row_major());
      d.m2.push_back(in.m2[i].row_major());
      d.angle.push_back(in.angle[i]);
    }
    return d;
  }();
  return data;
}

// Ours alone (no MuJoCo twin; the peers' files may have one).
#define OURS(name, OurOut, our_call) TRANSFORMS_TWIN_SIDE(name, ours, twin_inputs, OurOut, our_call)

// Ours and MuJoCo's; in mj_call `d` is mj_inputs().
#define TWIN(name, OurOut, our_call, MjOut, mj_call) \
  OURS(name, OurOut, our_call);                      \
  TRANSFORMS_TWIN_SIDE(name, mju, mj_inputs, MjOut, mj_call)

#define PLACE TRANSFORMS_PLACE

struct MjPose {
  MjVec pos;
  MjQuat quat;
};

// --- quaternion.h -----------------------------------------------------------------
TWIN(quat_multiply, Quaternion, PLACE(o[i], quat_multiply(d.q[i], d.q2[i])), MjQuat,
     mju_mulQuat(o[i].data(), d.q[i].data(), d.q2[i].data()));
TWIN(quat_conjugate, Quaternion, PLACE(o[i], quat_conjugate(d.q[i])), MjQuat,
     mju_negQuat(o[i].data(), d.q[i].data()));
TWIN(normalize, Quaternion, PLACE(o[i], normalize(d.q_scaled[i])), MjQuat,
     (o[i] = d.q_scaled[i], mju_normalize4(o[i].data())));
TWIN(quat_norm, double, o[i] = quat_norm(d.q_scaled[i]), double,
     o[i] = mju_norm(d.q_scaled[i].data(), 4));
TWIN(quat_dot, double, o[i] = quat_dot(d.q[i], d.q2[i]), double,
     o[i] = mju_dot(d.q[i].data(), d.q2[i].data(), 4));

// --- rotation.h -------------------------------------------------------------------
TWIN(quat_to_matrix, Mat3, PLACE(o[i], quat_to_matrix(d.q[i])), MjMat,
     mju_quat2Mat(o[i].data(), d.q[i].data()));
TWIN(matrix_to_quat, Quaternion, PLACE(o[i], matrix_to_quat(d.m[i])), MjQuat,
     mju_mat2Quat(o[i].data(), d.m[i].data()));
TWIN(rotate_vector, Vec3, PLACE(o[i], rotate_vector(d.q[i], d.v[i])), MjVec,
     mju_rotVecQuat(o[i].data(), d.v[i].data(), d.q[i].data()));
TWIN(rotate_vector_fast, Vec3, PLACE(o[i], rotate_vector_fast(d.q[i], d.v[i])), MjVec,
     mju_rotVecQuat(o[i].data(), d.v[i].data(), d.q[i].data()));
TWIN(rotate_by_matrix, Vec3, PLACE(o[i], rotate_by_matrix(d.m[i], d.v[i])), MjVec,
     mju_rotVecMat(o[i].data(), d.v[i].data(), d.m[i].data()));
TWIN(rotate_by_matrix_transpose, Vec3, PLACE(o[i], rotate_by_matrix_transpose(d.m[i], d.v[i])),
     MjVec, mju_rotVecMatT(o[i].data(), d.v[i].data(), d.m[i].data()));
TWIN(axis_angle_to_quat, Quaternion, PLACE(o[i], axis_angle_to_quat(d.axis[i], d.angle[i])), MjQuat,
     mju_axisAngle2Quat(o[i].data(), d.axis[i].data(), d.angle[i]));
TWIN(quat_z_to_vec, Quaternion, PLACE(o[i], quat_z_to_vec(d.v[i])), MjQuat,
     mju_quatZ2Vec(o[i].data(), d.v[i].data()));

// --- kinematics.h -----------------------------------------------------------------
TWIN(mul_quat_axis, Quaternion, PLACE(o[i], mul_quat_axis(d.q[i], d.v[i])), MjQuat,
     mju_mulQuatAxis(o[i].data(), d.q[i].data(), d.v[i].data()));
TWIN(deriv_quat, Quaternion, PLACE(o[i], deriv_quat(d.q[i], d.v[i])), MjQuat,
     mju_derivQuat(o[i].data(), d.q[i].data(), d.v[i].data()));
TWIN(quat_to_vel, Vec3, PLACE(o[i], quat_to_vel(d.q[i], 0.01)), MjVec,
     mju_quat2Vel(o[i].data(), d.q[i].data(), 0.01));
TWIN(sub_quat, Vec3, PLACE(o[i], sub_quat(d.q[i], d.q2[i])), MjVec,
     mju_subQuat(o[i].data(), d.q[i].data(), d.q2[i].data()));
// mju_quat2Vel with dt = 1 is the rotation vector: quat_log's twin.
TWIN(quat_log, Vec3, PLACE(o[i], quat_log(d.q[i])), MjVec,
     mju_quat2Vel(o[i].data(), d.q[i].data(), 1.0));
TWIN(quat_integrate, Quaternion, PLACE(o[i], quat_integrate(d.q[i], d.v[i], 0.01)), MjQuat,
     (o[i] = d.q[i], mju_quatIntegrate(o[i].data(), d.v[i].data(), 0.01)));

// --- vector.h ---------------------------------------------------------------------
TWIN(norm, double, o[i] = norm(d.v[i]), double, o[i] = mju_norm3(d.v[i].data()));
TWIN(normalize3, Vec3, PLACE(o[i], normalize3(d.v[i])), MjVec,
     (o[i] = d.v[i], mju_normalize3(o[i].data())));
TWIN(dot, double, o[i] = dot(d.v[i], d.axis[i]), double,
     o[i] = mju_dot3(d.v[i].data(), d.axis[i].data()));
TWIN(cross, Vec3, PLACE(o[i], cross(d.v[i], d.axis[i])), MjVec,
     mju_cross(o[i].data(), d.v[i].data(), d.axis[i].data()));
TWIN(mat3_product, Mat3, PLACE(o[i], d.m[i] * d.m2[i]), MjMat,
     mju_mulMatMat(o[i].data(), d.m[i].data(), d.m2[i].data(), 3, 3, 3));
TWIN(transpose, Mat3, PLACE(o[i], transpose(d.m[i])), MjMat,
     mju_transpose(o[i].data(), d.m[i].data(), 3, 3));

// --- frame.h ----------------------------------------------------------------------
TWIN(frame_transform_point, Vec3, PLACE(o[i], d.f[i].transform_point(d.v[i])), MjVec,
     mju_trnVecPose(o[i].data(), d.v[i].data(), d.q[i].data(), d.v[i].data()));
TWIN(frame_transform_vector, Vec3, PLACE(o[i], d.f[i].transform_vector(d.v[i])), MjVec,
     mju_rotVecQuat(o[i].data(), d.v[i].data(), d.q[i].data()));
TWIN(frame_compose, Frame, PLACE(o[i], d.f[i].compose(d.f[next_of(i)])), MjPose,
     mju_mulPose(o[i].pos.data(), o[i].quat.data(), d.v[i].data(), d.q[i].data(),
                 d.v[next_of(i)].data(), d.q[next_of(i)].data()));
TWIN(frame_inverse, Frame, PLACE(o[i], d.f[i].inverse()), MjPose,
     mju_negPose(o[i].pos.data(), o[i].quat.data(), d.v[i].data(), d.q[i].data()));

// --- lie.h, euler.h, the rest of frame.h and mat3.h: no MuJoCo twin -----------------
OURS(quat_exp, Quaternion, PLACE(o[i], quat_exp(d.rotation_vector[i])));
OURS(slerp, Quaternion, PLACE(o[i], slerp(d.q[i], d.q2[i], d.t[i])));
OURS(angular_distance, double, o[i] = angular_distance(d.q[i], d.q2[i]));
OURS(quat_to_euler_zyx, EulerDecomposition, PLACE(o[i], quat_to_euler(d.q[i], "ZYX")));
OURS(euler_to_quat_zyx, Quaternion, PLACE(o[i], euler_to_quat("ZYX", d.zyx[i])));
OURS(quat_to_rpy, RollPitchYaw, PLACE(o[i], quat_to_rpy(d.q[i])));
OURS(determinant, double, o[i] = determinant(d.m[i]));
OURS(frame_inverse_transform_point, Vec3, PLACE(o[i], d.f[i].inverse_transform_point(d.v[i])));
OURS(frame_between, Frame, PLACE(o[i], d.f[i].between(d.f[next_of(i)])));

#undef OURS
#undef TWIN
#undef PLACE

}  // namespace
}  // namespace transforms::bench
