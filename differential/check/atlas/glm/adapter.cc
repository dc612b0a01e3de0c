// transforms_check's C ABI written with glm 0.9.9 (libglm-dev), double
// precision throughout (glm::dquat, dvec3, dmat3, dualquat).
//
// What the glue crosses:
// - glm::dquat's constructor takes (w, x, y, z), but its storage (what
//   glm::make_quat and glm::value_ptr read and write) is [x, y, z, w] unless
//   GLM_FORCE_QUAT_DATA_WXYZ; the glue goes through the named members only.
// - glm::dmat3 is column-major: m[column][row]. The ABI's row-major mat[9]
//   is crossed element by element in to_rows / from_rows.
// - Frames are glm's dual quaternions (gtx/dual_quaternion.hpp, glm's own
//   rigid-transform type): ddualquat(rotation, translation), its product,
//   glm::inverse, and dualquat * point. The translation is read back as the
//   image of the origin.
// Hand-written (glm has no such call; said at each function): the short-way
// sign choice in quat_to_vel, sub_quat, quat_log and angular_distance (glm's
// log and angle do not pick the short way), and deriv_quat's 1/2 q (0, w).
// Not provided: normalize3_checked (glm::normalize has no status; a zero
// vector gives NaN).
// Euler angles: glm::dquat(dvec3(pitch, yaw, roll)) and glm::eulerAngles,
// which returns (pitch as x, yaw as y, roll as z): the angles are about x, y
// and z, in that order in the array.
#include <transforms_check/abi.h>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/dual_quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include <cstring>

namespace {

#ifdef TC_MISTAKE_make_quat
// The mistake: glm::make_quat and value_ptr copy glm's storage order
// [x, y, z, w], not the constructor's (w, x, y, z).
glm::dquat from_wxyz(const double* wxyz) { return glm::make_quat(wxyz); }
void to_wxyz(const glm::dquat& q, double* wxyz) { std::memcpy(wxyz, glm::value_ptr(q), 4 * sizeof(double)); }
#else
glm::dquat from_wxyz(const double* wxyz) { return glm::dquat(wxyz[0], wxyz[1], wxyz[2], wxyz[3]); }
void to_wxyz(const glm::dquat& q, double* wxyz) {
  wxyz[0] = q.w;
  wxyz[1] = q.x;
  wxyz[2] = q.y;
  wxyz[3] = q.z;
}
#endif
glm::dvec3 vec(const double* v) { return glm::dvec3(v[0], v[1], v[2]); }
void put(const glm::dvec3& v, double* out) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}

#ifdef TC_MISTAKE_column_major
// The mistake: glm's matrix memory (column after column) copied as the
// ABI's row-major nine numbers.
void to_rows(const glm::dmat3& m, double* rows) { std::memcpy(rows, glm::value_ptr(m), 9 * sizeof(double)); }
glm::dmat3 from_rows(const double* rows) { return glm::make_mat3(rows); }
#else
// glm::dmat3 is m[column][row].
void to_rows(const glm::dmat3& m, double* rows) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) rows[3 * r + c] = m[c][r];
  }
}
glm::dmat3 from_rows(const double* rows) { return glm::transpose(glm::make_mat3(rows)); }
#endif

glm::ddualquat frame(const double* pos, const double* quat) {
  return glm::ddualquat(from_wxyz(quat), vec(pos));
}
void put_frame(const glm::ddualquat& f, double* pos, double* quat) {
  put(f * glm::dvec3(0.0), pos);  // the frame's origin
  to_wxyz(f.real, quat);
}

// The short-way rotation vector of a unit q: glm::log of q or -q, whichever
// has w >= 0 (hand-written sign choice: glm::log keeps the long way for w < 0).
glm::dvec3 rotation_vector(glm::dquat q) {
  if (q.w < 0.0) q = -q;
  const glm::dquat l = glm::log(q);
  return 2.0 * glm::dvec3(l.x, l.y, l.z);
}

}  // namespace

extern "C" {

void tc_quat_multiply(double res[4], const double a[4], const double b[4]) {
  to_wxyz(from_wxyz(a) * from_wxyz(b), res);
}
void tc_quat_conjugate(double res[4], const double q[4]) { to_wxyz(glm::conjugate(from_wxyz(q)), res); }
void tc_quat_to_matrix(double res[9], const double q[4]) { to_rows(glm::mat3_cast(from_wxyz(q)), res); }
void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
  put(from_wxyz(q) * vec(v), res);
}
void tc_frame_compose(double res_pos[3], double res_quat[4], const double pos_ab[3],
                      const double quat_ab[4], const double pos_bc[3], const double quat_bc[4]) {
  put_frame(frame(pos_ab, quat_ab) * frame(pos_bc, quat_bc), res_pos, res_quat);
}
void tc_frame_inverse(double res_pos[3], double res_quat[4], const double pos[3],
                      const double quat[4]) {
  put_frame(glm::inverse(frame(pos, quat)), res_pos, res_quat);
}
void tc_frame_transform_point(double res[3], const double pos[3], const double quat[4],
                              const double point[3]) {
  put(frame(pos, quat) * vec(point), res);
}
void tc_frame_inverse_transform_point(double res[3], const double pos[3], const double quat[4],
                                      const double point[3]) {
  // glm: point * dualquat is inverse(dualquat) * point.
  put(vec(point) * frame(pos, quat), res);
}
void tc_quat_normalize(double res[4], const double q[4]) { to_wxyz(glm::normalize(from_wxyz(q)), res); }
void tc_mat3_product(double res[9], const double a[9], const double b[9]) {
  to_rows(from_rows(a) * from_rows(b), res);
}
void tc_rotate_by_matrix_transpose(double res[3], const double mat[9], const double v[3]) {
  // glm: a row vector times a matrix is M^T v.
  put(vec(v) * from_rows(mat), res);
}
void tc_matrix_to_quat(double res[4], const double mat[9]) {
  to_wxyz(glm::quat_cast(from_rows(mat)), res);
}
void tc_axis_angle_to_quat(double res[4], const double axis[3], double angle) {
  to_wxyz(glm::angleAxis(angle, vec(axis)), res);
}
void tc_quat_z_to_vec(double res[4], const double v[3]) {
  // glm::rotation wants both directions normalised.
  to_wxyz(glm::rotation(glm::dvec3(0.0, 0.0, 1.0), glm::normalize(vec(v))), res);
}
void tc_quat_to_vel(double res[3], const double q[4], double dt) {
  put(rotation_vector(from_wxyz(q)) / dt, res);
}
void tc_sub_quat(double res[3], const double qa[4], const double qb[4]) {
  // qb exp(res) = qa: the rotation vector of qb* qa.
  put(rotation_vector(glm::conjugate(from_wxyz(qb)) * from_wxyz(qa)), res);
}
void tc_deriv_quat(double res[4], const double q[4], const double vel[3]) {
  // Hand-written: glm has no quaternion derivative; 1/2 q (0, vel) in glm's
  // product.
  to_wxyz(0.5 * (from_wxyz(q) * glm::dquat(0.0, vec(vel))), res);
}
void tc_quat_log(double res[3], const double q[4]) { put(rotation_vector(from_wxyz(q)), res); }
void tc_angular_distance(double res[1], const double a[4], const double b[4]) {
  // glm::angle of a* b; the sign choice (w >= 0, the short way) is
  // hand-written: glm::angle answers up to 2 pi.
  glm::dquat d = glm::conjugate(from_wxyz(a)) * from_wxyz(b);
  if (d.w < 0.0) d = -d;
  res[0] = glm::angle(d);
}
void tc_euler_to_quat(double res[4], const double angles[3]) {
  to_wxyz(glm::dquat(glm::dvec3(angles[0], angles[1], angles[2])), res);
}
void tc_quat_to_euler(double res[3], const double q[4]) { put(glm::eulerAngles(from_wxyz(q)), res); }

}  // extern "C"
