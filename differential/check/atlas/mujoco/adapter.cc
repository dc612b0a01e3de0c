// The C ABI of transforms_check over MuJoCo 2.2's mju_* functions: the
// trivial adapter, since the ABI is MuJoCo's calling style ([w, x, y, z],
// row-major mat[9], output first) and the checker's twins are these very
// functions. It is the atlas's sanity line: whatever it reports is the
// checker's own noise floor, not a convention.
//
// What the glue crosses:
// - mju_normalize4 / mju_normalize3 normalise in place: the input is copied.
// - deriv_quat: the ABI's velocity is local (body frame), mju_derivQuat's is
//   the parent frame's ((0, vel) q / 2); the local form is q (0, vel) / 2,
//   which is mju_mulQuatAxis halved.
// - frame_inverse_transform_point: mju_negPose then mju_trnVecPose.
// - quat_log: mju_quat2Vel(q, 1), the ABI's own definition.
//
// Hand-written: normalize3_checked's status (MuJoCo has no checked
// normalise): nonzero when mju_normalize3's returned length is below
// mjMINVAL (where it substitutes +x) or not finite.
//
// Not provided: angular_distance (no mju_* computes it), Euler angles
// (MuJoCo 2.2 has no Euler API in mju_*).
//
// Mistakes (TC_MISTAKE_<id>):
// - deriv_world: deriv_quat as mju_derivQuat(q, vel) itself, whose velocity
//   is the parent frame's.
// - mulmatvec: rotate_by_matrix_transpose with mju_mulMatVec (R v) for
//   mju_mulMatTVec (R^T v).
#include <transforms_check/abi.h>

#include <mujoco/mujoco.h>

#include <cmath>

extern "C" {

void tc_quat_multiply(double res[4], const double a[4], const double b[4]) {
  mju_mulQuat(res, a, b);
}
void tc_quat_conjugate(double res[4], const double q[4]) { mju_negQuat(res, q); }
void tc_quat_to_matrix(double res[9], const double q[4]) { mju_quat2Mat(res, q); }
void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
  mju_rotVecQuat(res, v, q);
}
void tc_frame_compose(double res_pos[3], double res_quat[4], const double pos_ab[3],
                      const double quat_ab[4], const double pos_bc[3], const double quat_bc[4]) {
  mju_mulPose(res_pos, res_quat, pos_ab, quat_ab, pos_bc, quat_bc);
}
void tc_frame_inverse(double res_pos[3], double res_quat[4], const double pos[3],
                      const double quat[4]) {
  mju_negPose(res_pos, res_quat, pos, quat);
}
void tc_frame_transform_point(double res[3], const double pos[3], const double quat[4],
                              const double point[3]) {
  mju_trnVecPose(res, pos, quat, point);
}
void tc_frame_inverse_transform_point(double res[3], const double pos[3], const double quat[4],
                                      const double point[3]) {
  double b_from_a_pos[3];
  double b_from_a_quat[4];
  mju_negPose(b_from_a_pos, b_from_a_quat, pos, quat);
  mju_trnVecPose(res, b_from_a_pos, b_from_a_quat, point);
}
void tc_quat_normalize(double res[4], const double q[4]) {
  mju_copy4(res, q);
  mju_normalize4(res);
}
int tc_normalize3_checked(double res[3], const double v[3]) {
  mju_copy3(res, v);
  const double length = mju_normalize3(res);
  // Hand-written status: below mjMINVAL mju_normalize3 answers +x instead.
  return (std::isfinite(length) && length >= mjMINVAL) ? 0 : 1;
}
void tc_mat3_product(double res[9], const double a[9], const double b[9]) {
  mju_mulMatMat(res, a, b, 3, 3, 3);
}
void tc_rotate_by_matrix_transpose(double res[3], const double mat[9], const double v[3]) {
#ifdef TC_MISTAKE_mulmatvec
  mju_mulMatVec(res, mat, v, 3, 3);
#else
  mju_mulMatTVec(res, mat, v, 3, 3);
#endif
}
void tc_matrix_to_quat(double res[4], const double mat[9]) { mju_mat2Quat(res, mat); }
void tc_axis_angle_to_quat(double res[4], const double axis[3], double angle) {
  mju_axisAngle2Quat(res, axis, angle);
}
void tc_quat_z_to_vec(double res[4], const double v[3]) { mju_quatZ2Vec(res, v); }
void tc_quat_to_vel(double res[3], const double q[4], double dt) { mju_quat2Vel(res, q, dt); }
void tc_sub_quat(double res[3], const double qa[4], const double qb[4]) {
  mju_subQuat(res, qa, qb);
}
void tc_deriv_quat(double res[4], const double q[4], const double vel[3]) {
#ifdef TC_MISTAKE_deriv_world
  mju_derivQuat(res, q, vel);
#else
  mju_mulQuatAxis(res, q, vel);
  mju_scl(res, res, 0.5, 4);
#endif
}
void tc_quat_log(double res[3], const double q[4]) { mju_quat2Vel(res, q, 1); }

}  // extern "C"
