// transforms_check's C ABI written with ROS tf2 0.7's LinearMath
// (libtf2-dev): tf2::Quaternion, tf2::Vector3, tf2::Matrix3x3,
// tf2::Transform, double precision (tf2Scalar is double). tf2's LinearMath
// is a fork of Bullet's; its Euler API is ROS's roll-pitch-yaw.
//
// What the glue crosses:
// - tf2::Quaternion's constructor is (x, y, z, w), scalar LAST (ROS's
//   geometry_msgs order); from_wxyz / to_wxyz are the only crossing.
// - tf2::Matrix3x3 is three tf2::Vector3 rows of four doubles each (the
//   fourth is padding): element by element through m[row][column].
// - Frames are tf2::Transform(Quaternion, Vector3): operator*, inverse(),
//   operator()(point), invXform(point). A frame's rotation is read back with
//   getRotation (through its matrix), so its sign is tf2's choice.
// Hand-written (tf2 has no rotation-vector call; said at the function): the
// rotation vector in quat_to_vel, quat_log and sub_quat is tf2's
// getAngleShortestPath() times getAxis(), the axis flipped by hand when
// w < 0 (getAxis is the long way's axis).
// Not provided (tf2 has no such function): normalize3_checked (Vector3 has
// normalize() without a status), deriv_quat.
// Euler angles: Quaternion::setRPY(roll, pitch, yaw) ("fixed axis RPY":
// roll about x, pitch about y, yaw about z, all fixed axes) and
// Matrix3x3::getRPY(roll, pitch, yaw), the angles in that order.
#include <transforms_check/abi.h>

#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2/LinearMath/Vector3.h>

namespace {

#ifdef TC_MISTAKE_xyzw_ctor
// The mistake: the ABI's [w, x, y, z] handed to Quaternion(x, y, z, w) in
// array order, and read back the same way.
tf2::Quaternion from_wxyz(const double* q) { return tf2::Quaternion(q[0], q[1], q[2], q[3]); }
void to_wxyz(const tf2::Quaternion& q, double* out) {
  out[0] = q.x();
  out[1] = q.y();
  out[2] = q.z();
  out[3] = q.w();
}
#else
tf2::Quaternion from_wxyz(const double* q) { return tf2::Quaternion(q[1], q[2], q[3], q[0]); }
void to_wxyz(const tf2::Quaternion& q, double* out) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}
#endif
tf2::Vector3 vec(const double* v) { return tf2::Vector3(v[0], v[1], v[2]); }
void put(const tf2::Vector3& v, double* out) {
  out[0] = v.x();
  out[1] = v.y();
  out[2] = v.z();
}
tf2::Matrix3x3 from_rows(const double* m) {
  // Matrix3x3's nine-number constructor takes the rows in order.
  return tf2::Matrix3x3(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]);
}
void to_rows(const tf2::Matrix3x3& r, double* m) {
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) m[3 * row + col] = r[row][col];
  }
}
tf2::Transform frame(const double* pos, const double* quat) { return tf2::Transform(from_wxyz(quat), vec(pos)); }
void put_frame(const tf2::Transform& f, double* pos, double* quat) {
  put(f.getOrigin(), pos);
  to_wxyz(f.getRotation(), quat);
}

// The short-way rotation vector of a unit q. Hand-written around tf2's
// getAngleShortestPath (in [0, pi]) and getAxis (the axis of q as given,
// so of the long way when w < 0: flipped here).
tf2::Vector3 rotation_vector(const tf2::Quaternion& q) {
  const tf2::Vector3 axis = q.w() < 0.0 ? -q.getAxis() : q.getAxis();
  return axis * q.getAngleShortestPath();
}

}  // namespace

extern "C" {

void tc_quat_multiply(double res[4], const double a[4], const double b[4]) {
  to_wxyz(from_wxyz(a) * from_wxyz(b), res);
}
void tc_quat_conjugate(double res[4], const double q[4]) {
  // tf2::Quaternion::inverse() is the conjugate (tf2's quaternions are unit).
  to_wxyz(from_wxyz(q).inverse(), res);
}
void tc_quat_to_matrix(double res[9], const double q[4]) { to_rows(tf2::Matrix3x3(from_wxyz(q)), res); }
void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
  put(tf2::quatRotate(from_wxyz(q), vec(v)), res);
}
void tc_frame_compose(double res_pos[3], double res_quat[4], const double pos_ab[3],
                      const double quat_ab[4], const double pos_bc[3], const double quat_bc[4]) {
  put_frame(frame(pos_ab, quat_ab) * frame(pos_bc, quat_bc), res_pos, res_quat);
}
void tc_frame_inverse(double res_pos[3], double res_quat[4], const double pos[3],
                      const double quat[4]) {
  put_frame(frame(pos, quat).inverse(), res_pos, res_quat);
}
void tc_frame_transform_point(double res[3], const double pos[3], const double quat[4],
                              const double point[3]) {
  put(frame(pos, quat)(vec(point)), res);
}
void tc_frame_inverse_transform_point(double res[3], const double pos[3], const double quat[4],
                                      const double point[3]) {
  put(frame(pos, quat).invXform(vec(point)), res);
}
void tc_quat_normalize(double res[4], const double q[4]) { to_wxyz(from_wxyz(q).normalized(), res); }
void tc_mat3_product(double res[9], const double a[9], const double b[9]) {
  to_rows(from_rows(a) * from_rows(b), res);
}
void tc_rotate_by_matrix_transpose(double res[3], const double mat[9], const double v[3]) {
  // tf2: a row vector times a matrix is M^T v.
  put(vec(v) * from_rows(mat), res);
}
void tc_matrix_to_quat(double res[4], const double mat[9]) {
  tf2::Quaternion q;
  from_rows(mat).getRotation(q);
  to_wxyz(q, res);
}
void tc_axis_angle_to_quat(double res[4], const double axis[3], double angle) {
  to_wxyz(tf2::Quaternion(vec(axis), angle), res);
}
void tc_quat_z_to_vec(double res[4], const double v[3]) {
  // shortestArcQuat wants both directions normalised.
  to_wxyz(tf2::shortestArcQuat(tf2::Vector3(0, 0, 1), vec(v).normalized()), res);
}
void tc_quat_to_vel(double res[3], const double q[4], double dt) {
  put(rotation_vector(from_wxyz(q)) / dt, res);
}
void tc_sub_quat(double res[3], const double qa[4], const double qb[4]) {
  // qb exp(res) = qa: the rotation vector of qb* qa.
  put(rotation_vector(from_wxyz(qb).inverse() * from_wxyz(qa)), res);
}
void tc_quat_log(double res[3], const double q[4]) { put(rotation_vector(from_wxyz(q)), res); }
void tc_angular_distance(double res[1], const double a[4], const double b[4]) {
  res[0] = tf2::angleShortestPath(from_wxyz(a), from_wxyz(b));
}
void tc_euler_to_quat(double res[4], const double angles[3]) {
  tf2::Quaternion q;
#ifdef TC_MISTAKE_set_euler
  // The mistake: Quaternion::setEuler(yaw, pitch, roll) taken for setRPY's
  // yaw-pitch-roll; its yaw is about y, its pitch about x, its roll about z.
  q.setEuler(angles[2], angles[1], angles[0]);
#else
  q.setRPY(angles[0], angles[1], angles[2]);
#endif
  to_wxyz(q, res);
}
void tc_quat_to_euler(double res[3], const double q[4]) {
  tf2::Matrix3x3(from_wxyz(q)).getRPY(res[0], res[1], res[2]);
}

}  // extern "C"
