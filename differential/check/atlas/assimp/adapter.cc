// transforms_check's C ABI written with assimp 5.2's math types
// (libassimp-dev), in double precision: aiQuaterniont<double>,
// aiVector3t<double>, aiMatrix3x3t<double>, aiMatrix4x4t<double> (header
// templates; the library's own aiQuaternion etc. are ai_real, float).
//
// What the glue crosses:
// - aiQuaterniont(w, x, y, z), scalar first, as the ABI.
// - aiMatrix3x3t / aiMatrix4x4t are row-major (a1 a2 a3 is the first row),
//   as the ABI's mat[9]; crossed element by element.
// - Frames are aiMatrix4x4t(scaling 1, rotation, position): product,
//   Inverse() (a general 4x4 inverse), matrix * point; read back with
//   DecomposeNoScaling, so a frame's rotation sign is assimp's choice.
// Rotation vectors (quat_to_vel, sub_quat, quat_log) and angular_distance:
// aiMatrix4x4t::Decompose(scaling, axis, angle, position), assimp's
// axis-angle of a matrix.
// Not provided (assimp has no such function): normalize3_checked
// (aiVector3t::Normalize / NormalizeSafe have no status), deriv_quat.
// quat_z_to_vec: aiMatrix3x3t::FromToMatrix (Möller and Hughes), then the
// quaternion of that matrix (the ABI allows either sign).
// Euler angles: aiMatrix4x4t::FromEulerAnglesXYZ(x, y, z) and the Euler
// Decompose(scaling, rotation, position), the angles about x, y, z in that
// order.
#include <transforms_check/abi.h>

#include <assimp/matrix3x3.h>
#include <assimp/matrix4x4.h>
#include <assimp/quaternion.h>
#include <assimp/vector3.h>
// The template definitions; vector3.inl first, the others use its operators.
#include <assimp/vector3.inl>
#include <assimp/quaternion.inl>
#include <assimp/matrix3x3.inl>
#include <assimp/matrix4x4.inl>

namespace {

using Quat = aiQuaterniont<double>;
using Vec = aiVector3t<double>;
using Mat3 = aiMatrix3x3t<double>;
using Mat4 = aiMatrix4x4t<double>;

Quat from_wxyz(const double* q) { return Quat(q[0], q[1], q[2], q[3]); }
void to_wxyz(const Quat& q, double* out) {
  out[0] = q.w;
  out[1] = q.x;
  out[2] = q.y;
  out[3] = q.z;
}
Vec vec(const double* v) { return Vec(v[0], v[1], v[2]); }
void put(const Vec& v, double* out) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}
Mat3 from_rows(const double* m) { return Mat3(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]); }
void to_rows(const Mat3& r, double* m) {
  for (unsigned row = 0; row < 3; ++row) {
    for (unsigned col = 0; col < 3; ++col) m[3 * row + col] = r[row][col];
  }
}
Mat4 frame(const double* pos, const double* quat) { return Mat4(Vec(1, 1, 1), from_wxyz(quat), vec(pos)); }
void put_frame(const Mat4& f, double* pos, double* quat) {
  Quat rotation;
  Vec position;
  f.DecomposeNoScaling(rotation, position);
  put(position, pos);
  to_wxyz(rotation, quat);
}
// The rotation vector (angle * axis) of a rotation, through assimp's
// axis-angle Decompose of its 4x4 matrix.
Vec rotation_vector(const Quat& q) {
  Vec scaling, axis, position;
  double angle = 0;
  Mat4(Vec(1, 1, 1), q, Vec(0, 0, 0)).Decompose(scaling, axis, angle, position);
  return axis * angle;
}

}  // namespace

extern "C" {

void tc_quat_multiply(double res[4], const double a[4], const double b[4]) {
  to_wxyz(from_wxyz(a) * from_wxyz(b), res);
}
void tc_quat_conjugate(double res[4], const double q[4]) {
  Quat c = from_wxyz(q);
  to_wxyz(c.Conjugate(), res);
}
void tc_quat_to_matrix(double res[9], const double q[4]) { to_rows(from_wxyz(q).GetMatrix(), res); }
void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
  put(from_wxyz(q).Rotate(vec(v)), res);
}
void tc_frame_compose(double res_pos[3], double res_quat[4], const double pos_ab[3],
                      const double quat_ab[4], const double pos_bc[3], const double quat_bc[4]) {
  put_frame(frame(pos_ab, quat_ab) * frame(pos_bc, quat_bc), res_pos, res_quat);
}
void tc_frame_inverse(double res_pos[3], double res_quat[4], const double pos[3],
                      const double quat[4]) {
  Mat4 f = frame(pos, quat);
#ifdef TC_MISTAKE_transpose_inverse
  // The mistake: a rotation's inverse is its transpose, so the frame's is
  // taken to be too; the translation ends up in the bottom row.
  put_frame(f.Transpose(), res_pos, res_quat);
#else
  put_frame(f.Inverse(), res_pos, res_quat);
#endif
}
void tc_frame_transform_point(double res[3], const double pos[3], const double quat[4],
                              const double point[3]) {
  put(frame(pos, quat) * vec(point), res);
}
void tc_frame_inverse_transform_point(double res[3], const double pos[3], const double quat[4],
                                      const double point[3]) {
  Mat4 f = frame(pos, quat);
  put(f.Inverse() * vec(point), res);
}
void tc_quat_normalize(double res[4], const double q[4]) {
  Quat n = from_wxyz(q);
  to_wxyz(n.Normalize(), res);
}
void tc_mat3_product(double res[9], const double a[9], const double b[9]) {
  to_rows(from_rows(a) * from_rows(b), res);
}
void tc_rotate_by_matrix_transpose(double res[3], const double mat[9], const double v[3]) {
  Mat3 m = from_rows(mat);
  put(m.Transpose() * vec(v), res);
}
void tc_matrix_to_quat(double res[4], const double mat[9]) { to_wxyz(Quat(from_rows(mat)), res); }
void tc_axis_angle_to_quat(double res[4], const double axis[3], double angle) {
  to_wxyz(Quat(vec(axis), angle), res);
}
void tc_quat_z_to_vec(double res[4], const double v[3]) {
  // FromToMatrix wants both directions normalised.
  Vec to = vec(v);
  to.Normalize();
  Mat3 m;
  Mat3::FromToMatrix(Vec(0, 0, 1), to, m);
  to_wxyz(Quat(m), res);
}
void tc_quat_to_vel(double res[3], const double q[4], double dt) {
  put(rotation_vector(from_wxyz(q)) / dt, res);
}
void tc_sub_quat(double res[3], const double qa[4], const double qb[4]) {
  // qb exp(res) = qa: the rotation vector of qb* qa.
  Quat inverse_b = from_wxyz(qb);
  inverse_b.Conjugate();
  put(rotation_vector(inverse_b * from_wxyz(qa)), res);
}
void tc_quat_log(double res[3], const double q[4]) { put(rotation_vector(from_wxyz(q)), res); }
void tc_angular_distance(double res[1], const double a[4], const double b[4]) {
  Quat inverse_a = from_wxyz(a);
  inverse_a.Conjugate();
  Vec scaling, axis, position;
  double angle = 0;
  Mat4(Vec(1, 1, 1), inverse_a * from_wxyz(b), Vec(0, 0, 0)).Decompose(scaling, axis, angle, position);
  res[0] = angle;
}
void tc_euler_to_quat(double res[4], const double angles[3]) {
#ifdef TC_MISTAKE_euler_ctor
  // The mistake: the Euler constructor aiQuaterniont(roty, rotz, rotx)
  // taken for (x, y, z).
  to_wxyz(Quat(angles[0], angles[1], angles[2]), res);
#else
  Mat4 m;
  m.FromEulerAnglesXYZ(angles[0], angles[1], angles[2]);
  to_wxyz(Quat(Mat3(m)), res);
#endif
}
void tc_quat_to_euler(double res[3], const double q[4]) {
  Vec scaling, angles, position;
  Mat4(Vec(1, 1, 1), from_wxyz(q), Vec(0, 0, 0)).Decompose(scaling, angles, position);
  put(angles, res);
}

}  // extern "C"
