// transforms_check's C ABI written with OGRE 1.12's math (libogre-1.12-dev):
// Ogre::Quaternion, Ogre::Vector3, Ogre::Matrix3, Ogre::Affine3, Radian.
// Debian builds OGRE with OGRE_DOUBLE_PRECISION 0, so Ogre::Real (and
// Quaternion's members) are float: every double is rounded to float at the
// door and widened on the way out, and the checker sees single precision.
//
// What the glue crosses:
// - Ogre::Quaternion(w, x, y, z), scalar first, as the ABI.
// - Ogre::Matrix3 is row-major (Real m[3][3], m[row][column]), as the ABI.
// - Angles are Ogre::Radian, built explicitly from the ABI's radians.
// - Frames are Ogre::Affine3(position, orientation): operator*, inverse()
//   (an affine inverse), Affine3 * point; read back with getTrans() and
//   Quaternion(linear()), so a frame's rotation sign is OGRE's choice.
// Hand-written (OGRE has no such call; said at the function): the short way
// (w >= 0) before ToAngleAxis in quat_to_vel, sub_quat, quat_log and
// angular_distance (ToAngleAxis answers angles up to 2 pi).
// Not provided (OGRE has no such function): normalize3_checked
// (Vector3::normalise returns the old length, without refusing anything),
// deriv_quat.
// Euler angles: Matrix3::FromEulerAnglesYXZ / ToEulerAnglesYXZ(yaw, pitch,
// roll), the decomposition OGRE's Quaternion::getYaw documentation points
// to: yaw about y, then pitch about the new x, then roll about the newer z.
#include <transforms_check/abi.h>

#include <OgreMath.h>
#include <OgreMatrix3.h>
#include <OgreMatrix4.h>
#include <OgreQuaternion.h>
#include <OgreVector.h>

namespace {

Ogre::Real real(double x) { return static_cast<Ogre::Real>(x); }
Ogre::Quaternion from_wxyz(const double* q) { return Ogre::Quaternion(real(q[0]), real(q[1]), real(q[2]), real(q[3])); }
void to_wxyz(const Ogre::Quaternion& q, double* out) {
  out[0] = q.w;
  out[1] = q.x;
  out[2] = q.y;
  out[3] = q.z;
}
Ogre::Vector3 vec(const double* v) { return Ogre::Vector3(real(v[0]), real(v[1]), real(v[2])); }
void put(const Ogre::Vector3& v, double* out) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}
Ogre::Matrix3 from_rows(const double* m) {
  return Ogre::Matrix3(real(m[0]), real(m[1]), real(m[2]), real(m[3]), real(m[4]), real(m[5]), real(m[6]),
                       real(m[7]), real(m[8]));
}
void to_rows(const Ogre::Matrix3& r, double* m) {
  for (size_t row = 0; row < 3; ++row) {
    for (size_t col = 0; col < 3; ++col) m[3 * row + col] = r[row][col];
  }
}
Ogre::Affine3 frame(const double* pos, const double* quat) { return Ogre::Affine3(vec(pos), from_wxyz(quat)); }
void put_frame(const Ogre::Affine3& f, double* pos, double* quat) {
  put(f.getTrans(), pos);
  to_wxyz(Ogre::Quaternion(f.linear()), quat);
}
// The short-way rotation vector of a unit q: ToAngleAxis of whichever of q
// and -q has w >= 0 (hand-written sign choice).
Ogre::Vector3 rotation_vector(Ogre::Quaternion q) {
  if (q.w < 0) q = -q;
  Ogre::Radian angle;
  Ogre::Vector3 axis;
  q.ToAngleAxis(angle, axis);
  return axis * angle.valueRadians();
}

}  // namespace

extern "C" {

void tc_quat_multiply(double res[4], const double a[4], const double b[4]) {
  to_wxyz(from_wxyz(a) * from_wxyz(b), res);
}
void tc_quat_conjugate(double res[4], const double q[4]) {
  // UnitInverse is the conjugate ("apply to unit-length quaternion").
  to_wxyz(from_wxyz(q).UnitInverse(), res);
}
void tc_quat_to_matrix(double res[9], const double q[4]) {
  Ogre::Matrix3 m;
  from_wxyz(q).ToRotationMatrix(m);
  to_rows(m, res);
}
void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
  put(from_wxyz(q) * vec(v), res);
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
  put(frame(pos, quat) * vec(point), res);
}
void tc_frame_inverse_transform_point(double res[3], const double pos[3], const double quat[4],
                                      const double point[3]) {
  put(frame(pos, quat).inverse() * vec(point), res);
}
void tc_quat_normalize(double res[4], const double q[4]) {
  Ogre::Quaternion n = from_wxyz(q);
  n.normalise();
  to_wxyz(n, res);
}
void tc_mat3_product(double res[9], const double a[9], const double b[9]) {
  to_rows(from_rows(a) * from_rows(b), res);
}
void tc_rotate_by_matrix_transpose(double res[3], const double mat[9], const double v[3]) {
  put(from_rows(mat).Transpose() * vec(v), res);
}
void tc_matrix_to_quat(double res[4], const double mat[9]) { to_wxyz(Ogre::Quaternion(from_rows(mat)), res); }
void tc_axis_angle_to_quat(double res[4], const double axis[3], double angle) {
#ifdef TC_MISTAKE_degree_angle
  // The mistake: the angle wrapped as Ogre::Degree; the ABI's is in radians.
  to_wxyz(Ogre::Quaternion(Ogre::Degree(real(angle)), vec(axis)), res);
#else
  to_wxyz(Ogre::Quaternion(Ogre::Radian(real(angle)), vec(axis)), res);
#endif
}
void tc_quat_z_to_vec(double res[4], const double v[3]) {
  // getRotationTo wants both directions normalised.
#ifdef TC_MISTAKE_rotation_to_reversed
  // The mistake: v.getRotationTo(+z) read as "the rotation to v"; it is the
  // rotation taking v onto +z.
  to_wxyz(vec(v).normalisedCopy().getRotationTo(Ogre::Vector3::UNIT_Z), res);
#else
  to_wxyz(Ogre::Vector3::UNIT_Z.getRotationTo(vec(v).normalisedCopy()), res);
#endif
}
void tc_quat_to_vel(double res[3], const double q[4], double dt) {
  put(rotation_vector(from_wxyz(q)) / real(dt), res);
}
void tc_sub_quat(double res[3], const double qa[4], const double qb[4]) {
  // qb exp(res) = qa: the rotation vector of qb* qa.
  put(rotation_vector(from_wxyz(qb).UnitInverse() * from_wxyz(qa)), res);
}
void tc_quat_log(double res[3], const double q[4]) { put(rotation_vector(from_wxyz(q)), res); }
void tc_angular_distance(double res[1], const double a[4], const double b[4]) {
  res[0] = rotation_vector(from_wxyz(a).UnitInverse() * from_wxyz(b)).length();
}
void tc_euler_to_quat(double res[4], const double angles[3]) {
  Ogre::Matrix3 m;
  m.FromEulerAnglesYXZ(Ogre::Radian(real(angles[0])), Ogre::Radian(real(angles[1])), Ogre::Radian(real(angles[2])));
  to_wxyz(Ogre::Quaternion(m), res);
}
void tc_quat_to_euler(double res[3], const double q[4]) {
  Ogre::Matrix3 m;
  from_wxyz(q).ToRotationMatrix(m);
  Ogre::Radian yaw, pitch, roll;
  m.ToEulerAnglesYXZ(yaw, pitch, roll);
  res[0] = yaw.valueRadians();
  res[1] = pitch.valueRadians();
  res[2] = roll.valueRadians();
}

}  // extern "C"
