// The C ABI of transforms_check over MRPT 2.5's mrpt-math (CQuaternionDouble,
// CMatrixDouble33, TPose3D), as a careful MRPT user would write the glue with
// mrpt-math alone (CPose3D and CPose3DQuat live in mrpt-poses).
//
// What the glue crosses:
// - CQuaternionDouble's [0..3] are w, x, y, z: the ABI's order. Its (r, x, y,
//   z) constructor is not used: it flips q to w >= 0 (changing the sign of
//   every answer built on it) and throws for |q|^2 off 1 by 1e-3; the glue
//   fills an UNINITIALIZED_QUATERNION instead.
// - CMatrixDouble33 stores row-major; built with loadFromRawPointer (row-
//   major) and read with operator()(row, col).
// - crossProduct(q1, q2) computes the Hamilton product q1 q2 (although its doc
//   says "q2 applied after q1", which is q2 q1 in the ABI's reading: the
//   cross_order mistake believes the doc) and NORMALISES it to w >= 0, as
//   normalize() does: quaternion answers may come back negated.
// - ln() is 2 acos(w) / |xyz| times xyz: the glue calls
//   ensurePositiveRealPart() first for the short way.
// - Matrix products through asEigen() (MRPT's matrices are Eigen-backed).
//
// Hand-written from mrpt-math's primitives: the frames (compose, inverse,
// transform_point, inverse_transform_point) from crossProduct, conj,
// rotatePoint and inverseRotatePoint (mrpt-math's only frame, TPose3D, holds
// yaw-pitch-roll angles); sub_quat as ln of qb* qa.
//
// Not provided (no mrpt-math function): normalize3_checked, matrix_to_quat
// (CPose3D, in mrpt-poses), quat_z_to_vec, deriv_quat, angular_distance.
//
// Euler: TPose3D(0, 0, 0, yaw, pitch, roll).getAsQuaternion() and
// CQuaternion::rpy(roll, pitch, yaw), both meaning R = Rz(yaw) Ry(pitch)
// Rx(roll); the ABI's angles in TPose3D's order (yaw, pitch, roll).
//
// Mistakes (TC_MISTAKE_<id>):
// - cross_order: quat_multiply(a, b) as crossProduct(b, a), trusting the doc's
//   "q2 applied after q1".
// - rpy_order: quat_to_euler written in rpy()'s own argument order (roll,
//   pitch, yaw) while euler_to_quat takes TPose3D's (yaw, pitch, roll).
#include <transforms_check/abi.h>

#include <Eigen/Dense>  // asEigen() needs the full Eigen
#include <mrpt/math/CMatrixFixed.h>
#include <mrpt/math/CQuaternion.h>
#include <mrpt/math/CVectorFixed.h>
#include <mrpt/math/TPose3D.h>

#include <cmath>

namespace {

using mrpt::math::CMatrixDouble33;
using mrpt::math::CQuaternionDouble;

// Filled component by component: the (r, x, y, z) constructor flips q to
// w >= 0 and throws unless |q|^2 is within 1e-3 of 1.
CQuaternionDouble quat_from_wxyz(const double* wxyz) {
  CQuaternionDouble q(mrpt::math::UNINITIALIZED_QUATERNION);
  for (int i = 0; i < 4; ++i) q[i] = wxyz[i];
  return q;
}
void put_wxyz(const CQuaternionDouble& q, double* wxyz) {
  wxyz[0] = q.r();
  wxyz[1] = q.x();
  wxyz[2] = q.y();
  wxyz[3] = q.z();
}
CMatrixDouble33 mat_from_rows(const double* rows) {
  CMatrixDouble33 m;
  m.loadFromRawPointer(rows);
  return m;
}
void put_rows(const CMatrixDouble33& m, double* out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[3 * i + j] = m(i, j);
  }
}
void rotate(const CQuaternionDouble& q, const double* v, double* out) {
  q.rotatePoint(v[0], v[1], v[2], out[0], out[1], out[2]);
}
CQuaternionDouble product(const CQuaternionDouble& a, const CQuaternionDouble& b) {
  CQuaternionDouble ab;
  ab.crossProduct(a, b);
  return ab;
}
// The rotation vector of q, the short way.
void rotation_vector(CQuaternionDouble q, double* out) {
  q.ensurePositiveRealPart();
  mrpt::math::CVectorFixed<double, 3> log;
  q.ln_noresize(log);
  for (int i = 0; i < 3; ++i) out[i] = log[i];
}

}  // namespace

extern "C" {

void tc_quat_multiply(double res[4], const double a[4], const double b[4]) {
#ifdef TC_MISTAKE_cross_order
  put_wxyz(product(quat_from_wxyz(b), quat_from_wxyz(a)), res);
#else
  put_wxyz(product(quat_from_wxyz(a), quat_from_wxyz(b)), res);
#endif
}
void tc_quat_conjugate(double res[4], const double q[4]) { put_wxyz(quat_from_wxyz(q).conj(), res); }
void tc_quat_to_matrix(double res[9], const double q[4]) {
  CMatrixDouble33 m;
  quat_from_wxyz(q).rotationMatrixNoResize(m);
  put_rows(m, res);
}
void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
  rotate(quat_from_wxyz(q), v, res);
}
// Hand-written: a_from_c = (q_ab q_bc, q_ab p_bc + p_ab).
void tc_frame_compose(double res_pos[3], double res_quat[4], const double pos_ab[3],
                      const double quat_ab[4], const double pos_bc[3], const double quat_bc[4]) {
  const CQuaternionDouble q_ab = quat_from_wxyz(quat_ab);
  rotate(q_ab, pos_bc, res_pos);
  for (int i = 0; i < 3; ++i) res_pos[i] += pos_ab[i];
  put_wxyz(product(q_ab, quat_from_wxyz(quat_bc)), res_quat);
}
// Hand-written: b_from_a = (q*, -(q* p)).
void tc_frame_inverse(double res_pos[3], double res_quat[4], const double pos[3],
                      const double quat[4]) {
  const CQuaternionDouble q = quat_from_wxyz(quat);
  q.inverseRotatePoint(pos[0], pos[1], pos[2], res_pos[0], res_pos[1], res_pos[2]);
  for (int i = 0; i < 3; ++i) res_pos[i] = -res_pos[i];
  put_wxyz(q.conj(), res_quat);
}
// Hand-written: R p + t.
void tc_frame_transform_point(double res[3], const double pos[3], const double quat[4],
                              const double point[3]) {
  rotate(quat_from_wxyz(quat), point, res);
  for (int i = 0; i < 3; ++i) res[i] += pos[i];
}
// Hand-written: R^T (p - t).
void tc_frame_inverse_transform_point(double res[3], const double pos[3], const double quat[4],
                                      const double point[3]) {
  quat_from_wxyz(quat).inverseRotatePoint(point[0] - pos[0], point[1] - pos[1], point[2] - pos[2],
                                          res[0], res[1], res[2]);
}
void tc_quat_normalize(double res[4], const double q[4]) {
  CQuaternionDouble n = quat_from_wxyz(q);
  n.normalize();  // also makes w >= 0
  put_wxyz(n, res);
}
void tc_mat3_product(double res[9], const double a[9], const double b[9]) {
  put_rows(mat_from_rows(a) * mat_from_rows(b), res);
}
void tc_rotate_by_matrix_transpose(double res[3], const double mat[9], const double v[3]) {
  mrpt::math::CVectorFixed<double, 3> vector;
  for (int i = 0; i < 3; ++i) vector[i] = v[i];
  const Eigen::Vector3d rotated = mat_from_rows(mat).asEigen().transpose() * vector.asEigen();
  for (int i = 0; i < 3; ++i) res[i] = rotated[i];
}
void tc_axis_angle_to_quat(double res[4], const double axis[3], double angle) {
  mrpt::math::CVectorFixed<double, 3> rotation_vector;
  for (int i = 0; i < 3; ++i) rotation_vector[i] = angle * axis[i];
  put_wxyz(CQuaternionDouble::exp(rotation_vector), res);
}
void tc_quat_to_vel(double res[3], const double q[4], double dt) {
  rotation_vector(quat_from_wxyz(q), res);
  for (int i = 0; i < 3; ++i) res[i] /= dt;
}
void tc_sub_quat(double res[3], const double qa[4], const double qb[4]) {
  rotation_vector(product(quat_from_wxyz(qb).conj(), quat_from_wxyz(qa)), res);
}
void tc_quat_log(double res[3], const double q[4]) { rotation_vector(quat_from_wxyz(q), res); }
void tc_euler_to_quat(double res[4], const double angles[3]) {
  CQuaternionDouble q;
  mrpt::math::TPose3D(0, 0, 0, angles[0], angles[1], angles[2]).getAsQuaternion(q);
  put_wxyz(q, res);
}
void tc_quat_to_euler(double res[3], const double q[4]) {
  double roll = 0, pitch = 0, yaw = 0;
  quat_from_wxyz(q).rpy(roll, pitch, yaw);
#ifdef TC_MISTAKE_rpy_order
  res[0] = roll;
  res[1] = pitch;
  res[2] = yaw;
#else
  res[0] = yaw;
  res[1] = pitch;
  res[2] = roll;
#endif
}

}  // extern "C"
