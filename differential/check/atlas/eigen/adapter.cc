// The C ABI of transforms_check over Eigen 3.4 (Quaterniond, Matrix3d,
// AngleAxisd, Isometry3d), every function Eigen has, written as a careful
// Eigen user writes the glue.
//
// What the glue crosses:
// - Quaterniond's four-number constructor takes (w, x, y, z), but its
//   storage, coeffs() and Map<Quaterniond> over a double[4], is [x, y, z, w]:
//   every crossing goes through quat_from_wxyz / put_wxyz, whose names say
//   the order (the coeffs_order mistake maps the array instead).
// - Matrix3d is column-major; the ABI's row-major arrays cross through
//   Map<Matrix<double, 3, 3, RowMajor>> (the colmajor_map mistake maps them
//   as plain Matrix3d).
// - Frames: rotations compose as quaternions (no round trip through a
//   matrix, so the rotation keeps MuJoCo's sign); points go through
//   Isometry3d, Eigen's rigid transform, and its inverse(Eigen::Isometry).
// - Rotation vectors through AngleAxisd(q): Eigen 3.4 takes the short way
//   (angle in [0, pi], axis flipped when w < 0); the vector is angle * axis.
//
// Hand-written: nothing beyond those crossings.
//
// Not provided (Eigen has no such function): normalize3_checked (normalized()
// of a zero vector is zero, no status), deriv_quat.
//
// Euler: AngleAxisd(a0, Z) * AngleAxisd(a1, Y) * AngleAxisd(a2, X) and
// Matrix3d::eulerAngles(2, 1, 0): intrinsic Z-Y'-X'' (yaw, pitch, roll), the
// angles in the order eulerAngles returns them. Eigen 3.4 documents the ranges
// [0, pi] x [-pi, pi] x [-pi, pi] (the first angle is never negative).
//
// Mistakes (TC_MISTAKE_<id>):
// - coeffs_order: the ABI's arrays mapped as Map<Quaterniond>, i.e. read and
//   written in Eigen's storage order [x, y, z, w].
// - colmajor_map: the ABI's matrices mapped as Map<Matrix3d> (Eigen's default
//   column-major) instead of the row-major map.
#include <transforms_check/abi.h>

#include <Eigen/Geometry>

namespace {

using RowMajorMap = Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>;
using ConstRowMajorMap = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>;

// An ABI quaternion [w, x, y, z] as Eigen's: the constructor takes (w, x, y, z).
Eigen::Quaterniond quat_from_wxyz(const double* wxyz) {
#ifdef TC_MISTAKE_coeffs_order
  return Eigen::Quaterniond(Eigen::Map<const Eigen::Quaterniond>(wxyz));
#else
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
#endif
}
void put_wxyz(const Eigen::Quaterniond& q, double* wxyz) {
#ifdef TC_MISTAKE_coeffs_order
  Eigen::Map<Eigen::Quaterniond> target(wxyz);
  target = q;
#else
  wxyz[0] = q.w();
  wxyz[1] = q.x();
  wxyz[2] = q.y();
  wxyz[3] = q.z();
#endif
}
Eigen::Vector3d vec(const double* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
void put(const Eigen::Vector3d& v, double* out) {
  Eigen::Map<Eigen::Vector3d> target(out);
  target = v;
}
Eigen::Matrix3d mat_from_rows(const double* m) {
#ifdef TC_MISTAKE_colmajor_map
  return Eigen::Map<const Eigen::Matrix3d>(m);
#else
  return ConstRowMajorMap(m);
#endif
}
void put_rows(const Eigen::Matrix3d& m, double* out) {
#ifdef TC_MISTAKE_colmajor_map
  Eigen::Map<Eigen::Matrix3d> target(out);
  target = m;
#else
  RowMajorMap target(out);
  target = m;
#endif
}
Eigen::Isometry3d pose(const double* pos, const double* quat) {
  Eigen::Isometry3d a_from_b = Eigen::Isometry3d::Identity();
  a_from_b.linear() = quat_from_wxyz(quat).toRotationMatrix();
  a_from_b.translation() = vec(pos);
  return a_from_b;
}
Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q) {
  const Eigen::AngleAxisd turn(q);
  return turn.angle() * turn.axis();
}

}  // namespace

extern "C" {

void tc_quat_multiply(double res[4], const double a[4], const double b[4]) {
  put_wxyz(quat_from_wxyz(a) * quat_from_wxyz(b), res);
}
void tc_quat_conjugate(double res[4], const double q[4]) {
  put_wxyz(quat_from_wxyz(q).conjugate(), res);
}
void tc_quat_to_matrix(double res[9], const double q[4]) {
  put_rows(quat_from_wxyz(q).toRotationMatrix(), res);
}
void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
  put(quat_from_wxyz(q) * vec(v), res);
}
void tc_frame_compose(double res_pos[3], double res_quat[4], const double pos_ab[3],
                      const double quat_ab[4], const double pos_bc[3], const double quat_bc[4]) {
  const Eigen::Quaterniond q_ab = quat_from_wxyz(quat_ab);
  put(q_ab * vec(pos_bc) + vec(pos_ab), res_pos);
  put_wxyz(q_ab * quat_from_wxyz(quat_bc), res_quat);
}
void tc_frame_inverse(double res_pos[3], double res_quat[4], const double pos[3],
                      const double quat[4]) {
  const Eigen::Quaterniond b_from_a = quat_from_wxyz(quat).conjugate();
  put(-(b_from_a * vec(pos)), res_pos);
  put_wxyz(b_from_a, res_quat);
}
void tc_frame_transform_point(double res[3], const double pos[3], const double quat[4],
                              const double point[3]) {
  put(pose(pos, quat) * vec(point), res);
}
void tc_frame_inverse_transform_point(double res[3], const double pos[3], const double quat[4],
                                      const double point[3]) {
  put(pose(pos, quat).inverse(Eigen::Isometry) * vec(point), res);
}
void tc_quat_normalize(double res[4], const double q[4]) {
  put_wxyz(quat_from_wxyz(q).normalized(), res);
}
void tc_mat3_product(double res[9], const double a[9], const double b[9]) {
  put_rows(mat_from_rows(a) * mat_from_rows(b), res);
}
void tc_rotate_by_matrix_transpose(double res[3], const double mat[9], const double v[3]) {
  put(mat_from_rows(mat).transpose() * vec(v), res);
}
void tc_matrix_to_quat(double res[4], const double mat[9]) {
  put_wxyz(Eigen::Quaterniond(mat_from_rows(mat)), res);
}
void tc_axis_angle_to_quat(double res[4], const double axis[3], double angle) {
  put_wxyz(Eigen::Quaterniond(Eigen::AngleAxisd(angle, vec(axis))), res);
}
void tc_quat_z_to_vec(double res[4], const double v[3]) {
  put_wxyz(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), vec(v)), res);
}
void tc_quat_to_vel(double res[3], const double q[4], double dt) {
  put(rotation_vector(quat_from_wxyz(q)) / dt, res);
}
void tc_sub_quat(double res[3], const double qa[4], const double qb[4]) {
  put(rotation_vector(quat_from_wxyz(qb).conjugate() * quat_from_wxyz(qa)), res);
}
void tc_quat_log(double res[3], const double q[4]) { put(rotation_vector(quat_from_wxyz(q)), res); }
void tc_angular_distance(double res[1], const double a[4], const double b[4]) {
  res[0] = quat_from_wxyz(a).angularDistance(quat_from_wxyz(b));
}
void tc_euler_to_quat(double res[4], const double angles[3]) {
  const Eigen::Quaterniond q = Eigen::AngleAxisd(angles[0], Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(angles[1], Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(angles[2], Eigen::Vector3d::UnitX());
  put_wxyz(q, res);
}
void tc_quat_to_euler(double res[3], const double q[4]) {
  put(quat_from_wxyz(q).toRotationMatrix().eulerAngles(2, 1, 0), res);
}

}  // extern "C"
