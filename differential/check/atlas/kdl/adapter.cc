// transforms_check's C ABI written with Orocos KDL 1.5 (liborocos-kdl-dev),
// double precision (KDL::Rotation, KDL::Vector, KDL::Frame).
//
// What the glue crosses:
// - KDL has no quaternion type: a quaternion exists only at
//   Rotation::Quaternion(x, y, z, w) and Rotation::GetQuaternion(x, y, z, w),
//   both scalar LAST, around a 3x3 KDL::Rotation; from_wxyz / to_wxyz are
//   the only two places the order is crossed.
// - KDL::Rotation::data[9] is row-major, as the ABI's mat[9]; its
//   constructor Rotation(Vector x, Vector y, Vector z) takes COLUMNS.
// - A frame is KDL::Frame(Rotation, Vector): Frame * Frame, Frame::Inverse(),
//   Frame * Vector, Frame::Inverse(Vector). The rotation of a composed or
//   inverted frame is read back through GetQuaternion, so its sign is KDL's
//   choice (the same rotation as the ABI's, possibly -q).
// Hand-written (KDL has no quaternion arithmetic; said at each function):
// quat_multiply and quat_conjugate.
// Not provided (KDL has no such function): quat_normalize, quat_z_to_vec,
// deriv_quat, and axis_angle_to_quat: Rotation::Rot(axis, angle) is a matrix,
// whose quaternion through GetQuaternion has KDL's sign, not the turn's
// (cos(angle / 2) < 0 beyond a half turn), and KDL has no other way there.
// Euler angles: Rotation::RPY(roll, pitch, yaw) and GetRPY: roll about x,
// then pitch about the old (fixed) y, then yaw about the old z.
#include <transforms_check/abi.h>

#include <kdl/frames.hpp>

#include <cmath>

namespace {

#ifdef TC_MISTAKE_w_first
// The mistake: Rotation::Quaternion and GetQuaternion take (x, y, z, w), but
// the ABI's array is passed in its own order, w first.
KDL::Rotation from_wxyz(const double* wxyz) {
  return KDL::Rotation::Quaternion(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}
void to_wxyz(const KDL::Rotation& r, double* wxyz) { r.GetQuaternion(wxyz[0], wxyz[1], wxyz[2], wxyz[3]); }
#else
KDL::Rotation from_wxyz(const double* wxyz) {
  return KDL::Rotation::Quaternion(wxyz[1], wxyz[2], wxyz[3], wxyz[0]);
}
void to_wxyz(const KDL::Rotation& r, double* wxyz) { r.GetQuaternion(wxyz[1], wxyz[2], wxyz[3], wxyz[0]); }
#endif
KDL::Vector vec(const double* v) { return KDL::Vector(v[0], v[1], v[2]); }
void put(const KDL::Vector& v, double* out) {
  out[0] = v.x();
  out[1] = v.y();
  out[2] = v.z();
}

#ifdef TC_MISTAKE_rows_as_columns
// The mistake: Rotation(Vector, Vector, Vector) takes the three COLUMNS, and
// UnitX/UnitY/UnitZ are columns; here they are used as rows.
KDL::Rotation from_rows(const double* m) { return KDL::Rotation(vec(m), vec(m + 3), vec(m + 6)); }
void to_rows(const KDL::Rotation& r, double* m) {
  put(r.UnitX(), m);
  put(r.UnitY(), m + 3);
  put(r.UnitZ(), m + 6);
}
#else
// KDL::Rotation::data is row-major, as the ABI.
KDL::Rotation from_rows(const double* m) {
  return KDL::Rotation(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]);
}
void to_rows(const KDL::Rotation& r, double* m) {
  for (int i = 0; i < 9; ++i) m[i] = r.data[i];
}
#endif
KDL::Frame frame(const double* pos, const double* quat) { return KDL::Frame(from_wxyz(quat), vec(pos)); }
void put_frame(const KDL::Frame& f, double* pos, double* quat) {
  put(f.p, pos);
  to_wxyz(f.M, quat);
}

}  // namespace

extern "C" {

void tc_quat_multiply(double res[4], const double a[4], const double b[4]) {
  // Hand-written: KDL has no quaternion product (Rotation * Rotation and
  // GetQuaternion would lose the sign). The Hamilton product a b.
  res[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  res[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
  res[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
  res[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}
void tc_quat_conjugate(double res[4], const double q[4]) {
  // Hand-written: KDL has no quaternion conjugate.
  res[0] = q[0];
  res[1] = -q[1];
  res[2] = -q[2];
  res[3] = -q[3];
}
void tc_quat_to_matrix(double res[9], const double q[4]) { to_rows(from_wxyz(q), res); }
void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
  put(from_wxyz(q) * vec(v), res);
}
void tc_frame_compose(double res_pos[3], double res_quat[4], const double pos_ab[3],
                      const double quat_ab[4], const double pos_bc[3], const double quat_bc[4]) {
  put_frame(frame(pos_ab, quat_ab) * frame(pos_bc, quat_bc), res_pos, res_quat);
}
void tc_frame_inverse(double res_pos[3], double res_quat[4], const double pos[3],
                      const double quat[4]) {
  put_frame(frame(pos, quat).Inverse(), res_pos, res_quat);
}
void tc_frame_transform_point(double res[3], const double pos[3], const double quat[4],
                              const double point[3]) {
  put(frame(pos, quat) * vec(point), res);
}
void tc_frame_inverse_transform_point(double res[3], const double pos[3], const double quat[4],
                                      const double point[3]) {
  put(frame(pos, quat).Inverse(vec(point)), res);
}
int tc_normalize3_checked(double res[3], const double v[3]) {
  // Vector::Normalize returns the norm, and 0 with (1, 0, 0) when the vector
  // is shorter than its eps (KDL::epsilon, 1e-6, by default): KDL's own
  // status, as its documentation says to check it. A NaN norm (non-finite
  // input) is refused too.
  KDL::Vector u = vec(v);
  const double norm = u.Normalize();
  put(u, res);
  return norm > 0.0 && std::isfinite(norm) ? 0 : 1;
}
void tc_mat3_product(double res[9], const double a[9], const double b[9]) {
  to_rows(from_rows(a) * from_rows(b), res);
}
void tc_rotate_by_matrix_transpose(double res[3], const double mat[9], const double v[3]) {
  // Rotation::Inverse(v) is R^T v.
  put(from_rows(mat).Inverse(vec(v)), res);
}
void tc_matrix_to_quat(double res[4], const double mat[9]) { to_wxyz(from_rows(mat), res); }
void tc_quat_to_vel(double res[3], const double q[4], double dt) {
  // GetRot: the rotation vector, angle in [0, pi].
  put(from_wxyz(q).GetRot() / dt, res);
}
void tc_sub_quat(double res[3], const double qa[4], const double qb[4]) {
  // qb exp(res) = qa: the rotation vector of R_b^T R_a (body frame of b).
  put((from_wxyz(qb).Inverse() * from_wxyz(qa)).GetRot(), res);
}
void tc_quat_log(double res[3], const double q[4]) { put(from_wxyz(q).GetRot(), res); }
void tc_angular_distance(double res[1], const double a[4], const double b[4]) {
  KDL::Vector axis;
  res[0] = (from_wxyz(a).Inverse() * from_wxyz(b)).GetRotAngle(axis);
}
void tc_euler_to_quat(double res[4], const double angles[3]) {
  to_wxyz(KDL::Rotation::RPY(angles[0], angles[1], angles[2]), res);
}
void tc_quat_to_euler(double res[3], const double q[4]) {
  from_wxyz(q).GetRPY(res[0], res[1], res[2]);
}

}  // extern "C"
