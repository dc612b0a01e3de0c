// The C ABI of transforms_check over ceres-solver 2.1's rotation.h: the
// header-only templates over double, as a ceres user writing a cost
// function's rotations would call them. ceres has quaternion functions over
// plain arrays, no quaternion class, no matrix product and no frames.
//
// What the glue crosses:
// - Quaternions: rotation.h's q[0] is the scalar part, the ABI's order.
// - Matrices: QuaternionToRotation writes ROW major (its header's warning),
//   but RotationMatrixToQuaternion(const T* R, ...) reads COLUMN major; the
//   glue passes RowMajorAdapter3x3(mat) (the colmajor_r mistake passes mat).
// - Axis-angle: ceres' angle_axis is one 3-vector, angle times the unit axis.
// - Euler: EulerAnglesToRotationMatrix takes DEGREES, {pitch, roll, yaw}
//   about {x, y, z} as R = Rz Ry Rx (extrinsic x, y, z), row-major here; the
//   ABI's angles are radians, so the glue converts (the degrees mistake
//   does not).
//
// Hand-written from ceres' primitives (ceres has no such function):
// - quat_conjugate (a core function): [w, -x, -y, -z].
// - the frames (core functions): compose, inverse and transform_point from
//   QuaternionProduct, UnitQuaternionRotatePoint and the conjugate.
// - sub_quat: QuaternionToAngleAxis of qb* qa.
//
// Not provided (no ceres function): quat_normalize, normalize3_checked,
// mat3_product, rotate_by_matrix_transpose, quat_z_to_vec, deriv_quat,
// angular_distance, and quat_to_euler (ceres 2.1 converts Euler angles to a
// matrix only; RotationMatrixToEuler arrived in 2.2).
//
// Mistakes (TC_MISTAKE_<id>):
// - colmajor_r: RotationMatrixToQuaternion(mat, q) given the ABI's row-major
//   array, which it reads as column-major.
// - degrees: the ABI's radians handed to EulerAnglesToRotationMatrix, which
//   takes degrees.
#include <transforms_check/abi.h>

#include <ceres/rotation.h>

#include <numbers>

namespace {

// Hand-written: ceres has no conjugate.
void conjugate(const double q[4], double res[4]) {
  res[0] = q[0];
  res[1] = -q[1];
  res[2] = -q[2];
  res[3] = -q[3];
}

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

}  // namespace

extern "C" {

void tc_quat_multiply(double res[4], const double a[4], const double b[4]) {
  ceres::QuaternionProduct(a, b, res);
}
void tc_quat_conjugate(double res[4], const double q[4]) { conjugate(q, res); }
void tc_quat_to_matrix(double res[9], const double q[4]) { ceres::QuaternionToRotation(q, res); }
void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
  ceres::UnitQuaternionRotatePoint(q, v, res);
}
// Hand-written: a_from_c = (q_ab q_bc, q_ab p_bc + p_ab).
void tc_frame_compose(double res_pos[3], double res_quat[4], const double pos_ab[3],
                      const double quat_ab[4], const double pos_bc[3], const double quat_bc[4]) {
  double rotated[3];
  ceres::UnitQuaternionRotatePoint(quat_ab, pos_bc, rotated);
  for (int i = 0; i < 3; ++i) res_pos[i] = rotated[i] + pos_ab[i];
  ceres::QuaternionProduct(quat_ab, quat_bc, res_quat);
}
// Hand-written: b_from_a = (q*, -(q* p)).
void tc_frame_inverse(double res_pos[3], double res_quat[4], const double pos[3],
                      const double quat[4]) {
  conjugate(quat, res_quat);
  double rotated[3];
  ceres::UnitQuaternionRotatePoint(res_quat, pos, rotated);
  for (int i = 0; i < 3; ++i) res_pos[i] = -rotated[i];
}
// Hand-written: R p + t.
void tc_frame_transform_point(double res[3], const double pos[3], const double quat[4],
                              const double point[3]) {
  double rotated[3];
  ceres::UnitQuaternionRotatePoint(quat, point, rotated);
  for (int i = 0; i < 3; ++i) res[i] = rotated[i] + pos[i];
}
// Hand-written: R^T (p - t).
void tc_frame_inverse_transform_point(double res[3], const double pos[3], const double quat[4],
                                      const double point[3]) {
  double inverse[4];
  conjugate(quat, inverse);
  const double offset[3] = {point[0] - pos[0], point[1] - pos[1], point[2] - pos[2]};
  ceres::UnitQuaternionRotatePoint(inverse, offset, res);
}
void tc_matrix_to_quat(double res[4], const double mat[9]) {
#ifdef TC_MISTAKE_colmajor_r
  ceres::RotationMatrixToQuaternion(mat, res);
#else
  ceres::RotationMatrixToQuaternion(ceres::RowMajorAdapter3x3(mat), res);
#endif
}
void tc_axis_angle_to_quat(double res[4], const double axis[3], double angle) {
  const double angle_axis[3] = {angle * axis[0], angle * axis[1], angle * axis[2]};
  ceres::AngleAxisToQuaternion(angle_axis, res);
}
void tc_quat_to_vel(double res[3], const double q[4], double dt) {
  double angle_axis[3];
  ceres::QuaternionToAngleAxis(q, angle_axis);
  for (int i = 0; i < 3; ++i) res[i] = angle_axis[i] / dt;
}
void tc_sub_quat(double res[3], const double qa[4], const double qb[4]) {
  double qb_inverse[4];
  conjugate(qb, qb_inverse);
  double difference[4];
  ceres::QuaternionProduct(qb_inverse, qa, difference);
  ceres::QuaternionToAngleAxis(difference, res);
}
void tc_quat_log(double res[3], const double q[4]) { ceres::QuaternionToAngleAxis(q, res); }
void tc_euler_to_quat(double res[4], const double angles[3]) {
#ifdef TC_MISTAKE_degrees
  const double degrees[3] = {angles[0], angles[1], angles[2]};
#else
  const double degrees[3] = {angles[0] * kDegreesPerRadian, angles[1] * kDegreesPerRadian,
                             angles[2] * kDegreesPerRadian};
#endif
  double rows[9];
  ceres::EulerAnglesToRotationMatrix(degrees, 3, rows);
  ceres::RotationMatrixToQuaternion(ceres::RowMajorAdapter3x3(static_cast<const double*>(rows)),
                                    res);
}

}  // extern "C"
