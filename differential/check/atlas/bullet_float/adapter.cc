// transforms_check's C ABI written with Bullet 3.24's LinearMath
// (libbullet-dev): btQuaternion, btVector3, btMatrix3x3, btTransform,
// btTransformUtil. One source for both of Debian's builds: compiled as is it
// is the default build (btScalar is float, library libLinearMath); with
// BT_USE_DOUBLE_PRECISION (pkg-config bullet-float64) btScalar is double
// and it links libLinearMath-float64 (../bullet_double/ builds it so).
//
// What the glue crosses:
// - btScalar: every double in is rounded to btScalar at the door (bt() and
//   the vector and quaternion builders) and widened on the way out, so a
//   float build answers in single precision and the checker sees it.
// - btQuaternion's constructor is (x, y, z, w), scalar LAST; from_wxyz /
//   to_wxyz are the only crossing.
// - btMatrix3x3 is three btVector3 rows, each four btScalars wide (16 or 32
//   bytes): its memory is not nine contiguous numbers; element by element
//   through m[row][column].
// - Frames are btTransform(btQuaternion, btVector3): operator*, inverse(),
//   operator()(point), invXform(point). A frame's rotation is read back with
//   getRotation (through its matrix), so its sign is Bullet's choice.
// Not provided (Bullet has no such function): normalize3_checked
// (safeNormalize answers (1, 0, 0) for a short vector, no status) and
// deriv_quat.
// quat_to_vel, quat_log, sub_quat: btTransformUtil's velocity from two
// orientations (calculateVelocityQuaternion / calculateDiffAxisAngleQuaternion),
// which gives a WORLD-frame angular velocity; sub_quat turns it into b's
// frame with quatRotate (the ABI's local velocity).
// Euler angles: btQuaternion::setEulerZYX(yawZ, pitchY, rollX) and
// getEulerZYX(yawZ, pitchY, rollX), the angles in that order: yaw about z,
// then pitch about the new y, then roll about the newer x.
#include <transforms_check/abi.h>

#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btTransform.h>
#include <LinearMath/btTransformUtil.h>
#include <LinearMath/btVector3.h>

#include <cstring>

namespace {

btScalar bt(double x) { return static_cast<btScalar>(x); }

btQuaternion from_wxyz(const double* q) { return btQuaternion(bt(q[1]), bt(q[2]), bt(q[3]), bt(q[0])); }
void to_wxyz(const btQuaternion& q, double* out) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}
btVector3 vec(const double* v) { return btVector3(bt(v[0]), bt(v[1]), bt(v[2])); }
void put(const btVector3& v, double* out) {
  out[0] = v.x();
  out[1] = v.y();
  out[2] = v.z();
}

#ifdef TC_MISTAKE_rows_of_4
// The mistake: btMatrix3x3's memory copied as nine contiguous numbers; its
// rows are btVector3s of four btScalars (the fourth is padding).
btMatrix3x3 from_rows(const double* m) {
  btScalar packed[9];
  for (int i = 0; i < 9; ++i) packed[i] = bt(m[i]);
  btMatrix3x3 r;
  std::memcpy(static_cast<void*>(&r), packed, sizeof packed);
  return r;
}
void to_rows(const btMatrix3x3& r, double* m) {
  btScalar packed[9];
  std::memcpy(packed, static_cast<const void*>(&r), sizeof packed);
  for (int i = 0; i < 9; ++i) m[i] = packed[i];
}
#else
btMatrix3x3 from_rows(const double* m) {
  // btMatrix3x3's nine-number constructor takes the rows in order.
  return btMatrix3x3(bt(m[0]), bt(m[1]), bt(m[2]), bt(m[3]), bt(m[4]), bt(m[5]), bt(m[6]), bt(m[7]),
                     bt(m[8]));
}
void to_rows(const btMatrix3x3& r, double* m) {
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) m[3 * row + col] = r[row][col];
  }
}
#endif
btTransform frame(const double* pos, const double* quat) { return btTransform(from_wxyz(quat), vec(pos)); }
void put_frame(const btTransform& f, double* pos, double* quat) {
  put(f.getOrigin(), pos);
  to_wxyz(f.getRotation(), quat);
}

// The world-frame angular velocity turning orn0 into orn1 in dt
// (btTransformUtil: the short way, orn1 picked nearest orn0).
btVector3 world_velocity(const btQuaternion& orn0, const btQuaternion& orn1, btScalar dt) {
  btVector3 linear, angular;
  const btVector3 origin(0, 0, 0);
  btTransformUtil::calculateVelocityQuaternion(origin, origin, orn0, orn1, dt, linear, angular);
  return angular;
}

}  // namespace

extern "C" {

void tc_quat_multiply(double res[4], const double a[4], const double b[4]) {
  to_wxyz(from_wxyz(a) * from_wxyz(b), res);
}
void tc_quat_conjugate(double res[4], const double q[4]) {
  // btQuaternion::inverse() is the conjugate (Bullet's quaternions are unit).
  to_wxyz(from_wxyz(q).inverse(), res);
}
void tc_quat_to_matrix(double res[9], const double q[4]) { to_rows(btMatrix3x3(from_wxyz(q)), res); }
void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
#ifdef TC_MISTAKE_quat_times_vector
  // The mistake: btQuaternion * btVector3 is the quaternion product q (v, 0),
  // not the rotated vector; its vector part taken as the answer.
  const btQuaternion product = from_wxyz(q) * vec(v);
  put(btVector3(product.x(), product.y(), product.z()), res);
#else
  put(quatRotate(from_wxyz(q), vec(v)), res);
#endif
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
  // Bullet: a row vector times a matrix is M^T v.
  put(vec(v) * from_rows(mat), res);
}
void tc_matrix_to_quat(double res[4], const double mat[9]) {
  btQuaternion q;
  from_rows(mat).getRotation(q);
  to_wxyz(q, res);
}
void tc_axis_angle_to_quat(double res[4], const double axis[3], double angle) {
  to_wxyz(btQuaternion(vec(axis), bt(angle)), res);
}
void tc_quat_z_to_vec(double res[4], const double v[3]) {
  // shortestArcQuat wants both directions normalised.
  to_wxyz(shortestArcQuat(btVector3(0, 0, 1), vec(v).normalized()), res);
}
void tc_quat_to_vel(double res[3], const double q[4], double dt) {
  // From the identity, world and local velocities agree.
  put(world_velocity(btQuaternion::getIdentity(), from_wxyz(q), bt(dt)), res);
}
void tc_sub_quat(double res[3], const double qa[4], const double qb[4]) {
  // qb exp(res) = qa with res in qb's frame: btTransformUtil's world-frame
  // velocity from qb to qa, expressed in qb's frame.
  const btQuaternion orn_b = from_wxyz(qb);
  put(quatRotate(orn_b.inverse(), world_velocity(orn_b, from_wxyz(qa), 1)), res);
}
void tc_quat_log(double res[3], const double q[4]) {
  put(world_velocity(btQuaternion::getIdentity(), from_wxyz(q), 1), res);
}
void tc_angular_distance(double res[1], const double a[4], const double b[4]) {
  res[0] = from_wxyz(a).angleShortestPath(from_wxyz(b));
}
void tc_euler_to_quat(double res[4], const double angles[3]) {
  btQuaternion q;
  q.setEulerZYX(bt(angles[0]), bt(angles[1]), bt(angles[2]));
  to_wxyz(q, res);
}
void tc_quat_to_euler(double res[3], const double q[4]) {
  btScalar yaw_z, pitch_y, roll_x;
  from_wxyz(q).getEulerZYX(yaw_z, pitch_y, roll_x);
  res[0] = yaw_z;
  res[1] = pitch_y;
  res[2] = roll_x;
}

}  // extern "C"
