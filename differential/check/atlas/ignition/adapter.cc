// The C ABI of transforms_check over ignition-math 6 (Quaterniond, Matrix3d,
// Pose3d), written as a careful Gazebo user would write the glue.
//
// What the glue crosses:
// - ignition::math::Quaterniond's four-number constructor takes (w, x, y, z),
//   the ABI's order, and W()/X()/Y()/Z() read it back: no reordering.
// - Matrix3d is row-major (its nine-number constructor and operator()(row,
//   col) both), the ABI's layout.
// - Pose3d(pos, rot) is a_from_b; its operator* composes X_OP * X_PQ = X_OQ
//   (the inner names meet), its operator+ the other way round (B + A, see the
//   pose_plus mistake). CoordPositionAdd(point) is R p + t.
//
// Hand-written (ignition has no such function, only the primitives used):
// - quat_log: 2 Log().xyz after choosing the sign w >= 0 (Log() is the half
//   angle and does not pick the short way by itself); quat_to_vel and
//   sub_quat are that rotation vector over dt, and of qb^-1 qa.
//
// Not provided (ignition has nothing that computes them): normalize3_checked
// (Vector3d::Normalize() leaves a zero vector as it is, no status),
// deriv_quat (only Integrate(), a finite step), angular_distance.
//
// Euler: Quaterniond(roll, pitch, yaw) and Euler(), angles (roll, pitch, yaw):
// the header says "roll, pitch, yaw around a fixed body frame axis".
//
// Mistakes (TC_MISTAKE_<id>):
// - ros_order: the ABI's array read as ROS's tf2::Quaternion(x, y, z, w) is
//   built, i.e. Quaterniond(q[3], q[0], q[1], q[2]).
// - pose_plus: frame_compose as pose_ab + pose_bc, reading operator+ as
//   "a then b" although its doc says B + A composes A then B.
#include <transforms_check/abi.h>

#include <ignition/math/Matrix3.hh>
#include <ignition/math/Pose3.hh>
#include <ignition/math/Quaternion.hh>
#include <ignition/math/Vector3.hh>

namespace {

using ignition::math::Matrix3d;
using ignition::math::Pose3d;
using ignition::math::Quaterniond;
using ignition::math::Vector3d;

// An ABI quaternion [w, x, y, z] as ignition's (w, x, y, z) constructor takes it.
Quaterniond quat_from_wxyz(const double* wxyz) {
#ifdef TC_MISTAKE_ros_order
  // The mistake: tf2's Quaternion(x, y, z, w) order carried over.
  return Quaterniond(wxyz[3], wxyz[0], wxyz[1], wxyz[2]);
#else
  return Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
#endif
}
void put_wxyz(const Quaterniond& q, double* wxyz) {
  wxyz[0] = q.W();
  wxyz[1] = q.X();
  wxyz[2] = q.Y();
  wxyz[3] = q.Z();
}
Vector3d vec(const double* v) { return Vector3d(v[0], v[1], v[2]); }
void put(const Vector3d& v, double* out) {
  out[0] = v.X();
  out[1] = v.Y();
  out[2] = v.Z();
}
Matrix3d mat_from_rows(const double* m) {
  return Matrix3d(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]);
}
void put_rows(const Matrix3d& m, double* out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[3 * i + j] = m(i, j);
  }
}
Pose3d pose(const double* pos, const double* quat) { return Pose3d(vec(pos), quat_from_wxyz(quat)); }
void put_pose(const Pose3d& f, double* pos, double* quat) {
  put(f.Pos(), pos);
  put_wxyz(f.Rot(), quat);
}

// Hand-written: the rotation vector of q, the short way. Log() returns the
// half angle times the axis, of whichever sign q has.
Vector3d rotation_vector(const Quaterniond& q) {
  const Quaterniond short_way = q.W() < 0 ? -q : q;
  const Quaterniond log = short_way.Log();
  return Vector3d(log.X(), log.Y(), log.Z()) * 2.0;
}

}  // namespace

extern "C" {

void tc_quat_multiply(double res[4], const double a[4], const double b[4]) {
  put_wxyz(quat_from_wxyz(a) * quat_from_wxyz(b), res);
}
// Inverse() divides by the squared norm: for the unit inputs the ABI
// promises, the conjugate.
void tc_quat_conjugate(double res[4], const double q[4]) {
  put_wxyz(quat_from_wxyz(q).Inverse(), res);
}
void tc_quat_to_matrix(double res[9], const double q[4]) {
  put_rows(Matrix3d(quat_from_wxyz(q)), res);
}
void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
  put(quat_from_wxyz(q).RotateVector(vec(v)), res);
}
void tc_frame_compose(double res_pos[3], double res_quat[4], const double pos_ab[3],
                      const double quat_ab[4], const double pos_bc[3], const double quat_bc[4]) {
  const Pose3d a_from_b = pose(pos_ab, quat_ab);
  const Pose3d b_from_c = pose(pos_bc, quat_bc);
#ifdef TC_MISTAKE_pose_plus
  put_pose(a_from_b + b_from_c, res_pos, res_quat);
#else
  put_pose(a_from_b * b_from_c, res_pos, res_quat);
#endif
}
void tc_frame_inverse(double res_pos[3], double res_quat[4], const double pos[3],
                      const double quat[4]) {
  put_pose(pose(pos, quat).Inverse(), res_pos, res_quat);
}
void tc_frame_transform_point(double res[3], const double pos[3], const double quat[4],
                              const double point[3]) {
  put(pose(pos, quat).CoordPositionAdd(vec(point)), res);
}
void tc_frame_inverse_transform_point(double res[3], const double pos[3], const double quat[4],
                                      const double point[3]) {
  put(pose(pos, quat).Inverse().CoordPositionAdd(vec(point)), res);
}
void tc_quat_normalize(double res[4], const double q[4]) {
  put_wxyz(quat_from_wxyz(q).Normalized(), res);
}
void tc_mat3_product(double res[9], const double a[9], const double b[9]) {
  put_rows(mat_from_rows(a) * mat_from_rows(b), res);
}
void tc_rotate_by_matrix_transpose(double res[3], const double mat[9], const double v[3]) {
  put(mat_from_rows(mat).Transposed() * vec(v), res);
}
void tc_matrix_to_quat(double res[4], const double mat[9]) {
  put_wxyz(Quaterniond(mat_from_rows(mat)), res);
}
void tc_axis_angle_to_quat(double res[4], const double axis[3], double angle) {
  put_wxyz(Quaterniond(vec(axis), angle), res);
}
void tc_quat_z_to_vec(double res[4], const double v[3]) {
  Quaterniond q;
  q.From2Axes(Vector3d::UnitZ, vec(v));
  put_wxyz(q, res);
}
void tc_quat_to_vel(double res[3], const double q[4], double dt) {
  put(rotation_vector(quat_from_wxyz(q)) / dt, res);
}
void tc_sub_quat(double res[3], const double qa[4], const double qb[4]) {
  put(rotation_vector(quat_from_wxyz(qb).Inverse() * quat_from_wxyz(qa)), res);
}
void tc_quat_log(double res[3], const double q[4]) {
  put(rotation_vector(quat_from_wxyz(q)), res);
}
void tc_euler_to_quat(double res[4], const double angles[3]) {
  put_wxyz(Quaterniond(angles[0], angles[1], angles[2]), res);
}
void tc_quat_to_euler(double res[3], const double q[4]) {
  put(quat_from_wxyz(q).Euler(), res);
}

}  // extern "C"
