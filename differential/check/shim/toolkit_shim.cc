// The C ABI of transforms_check (transforms_check/abi.h) over this toolkit:
// every tc_* function is one toolkit call, its arrays crossed by the named
// [w, x, y, z] and row-major conversions. Built as a shared library against
// the real toolkit (transforms_check_toolkit: the checker's run on our own
// library) and against every mutant toolkit of the catalog (each must be
// diagnosed as itself). Also installed, as the example of a C ABI library.
#include <transforms_check/abi.h>

#include <algorithm>
#include <span>

#include "transforms/transforms.h"

namespace {

using transforms::Frame;
using transforms::Mat3;
using transforms::Quaternion;
using transforms::Vec3;

Quaternion quat(const double* wxyz) {
  return transforms::from_wxyz(std::span<const double, 4>(wxyz, 4));
}
Vec3 vec(const double* xyz) { return Vec3::from_array(std::span<const double, 3>(xyz, 3)); }
Mat3 mat(const double* rows) { return Mat3::from_row_major(std::span<const double, 9>(rows, 9)); }
Frame frame(const double* pos, const double* q) { return Frame(quat(q), vec(pos)); }

void put(double* res, const Quaternion& q) { std::ranges::copy(transforms::to_wxyz(q), res); }
void put(double* res, const Vec3& v) { std::ranges::copy(v.to_array(), res); }
void put(double* res, const Mat3& m) { std::ranges::copy(m.row_major(), res); }
void put(double* pos, double* q, const Frame& f) {
  put(pos, f.translation());
  put(q, f.rotation());
}

}  // namespace

extern "C" {

void tc_quat_multiply(double res[4], const double a[4], const double b[4]) {
  put(res, transforms::quat_multiply(quat(a), quat(b)));
}
void tc_quat_conjugate(double res[4], const double q[4]) {
  put(res, transforms::quat_conjugate(quat(q)));
}
void tc_quat_to_matrix(double res[9], const double q[4]) {
  put(res, transforms::quat_to_matrix(quat(q)));
}
// The fast path (what every Frame spends its quaternion on); the chapter's
// sandwich, rotate_vector, computes the same rotation.
void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
  put(res, transforms::rotate_vector_fast(quat(q), vec(v)));
}
void tc_frame_compose(double res_pos[3], double res_quat[4], const double pos_ab[3],
                      const double quat_ab[4], const double pos_bc[3], const double quat_bc[4]) {
  put(res_pos, res_quat, frame(pos_ab, quat_ab).compose(frame(pos_bc, quat_bc)));
}
void tc_frame_inverse(double res_pos[3], double res_quat[4], const double pos[3],
                      const double quat[4]) {
  put(res_pos, res_quat, frame(pos, quat).inverse());
}
void tc_frame_transform_point(double res[3], const double pos[3], const double quat[4],
                              const double point[3]) {
  put(res, frame(pos, quat).transform_point(vec(point)));
}
void tc_frame_inverse_transform_point(double res[3], const double pos[3], const double quat[4],
                                      const double point[3]) {
  put(res, frame(pos, quat).inverse_transform_point(vec(point)));
}
void tc_quat_normalize(double res[4], const double q[4]) {
  put(res, transforms::normalize(quat(q)));
}
int tc_normalize3_checked(double res[3], const double v[3]) {
  const auto result = transforms::normalize3_checked(vec(v));
  if (!result.ok()) return 1;
  put(res, result.value());
  return 0;
}
void tc_mat3_product(double res[9], const double a[9], const double b[9]) {
  put(res, mat(a) * mat(b));
}
void tc_rotate_by_matrix_transpose(double res[3], const double m[9], const double v[3]) {
  put(res, transforms::rotate_by_matrix_transpose(mat(m), vec(v)));
}
void tc_matrix_to_quat(double res[4], const double m[9]) {
  put(res, transforms::matrix_to_quat(mat(m)));
}
void tc_axis_angle_to_quat(double res[4], const double axis[3], double angle) {
  put(res, transforms::axis_angle_to_quat(vec(axis), angle));
}
void tc_quat_z_to_vec(double res[4], const double v[3]) {
  put(res, transforms::quat_z_to_vec(vec(v)));
}
void tc_quat_to_vel(double res[3], const double q[4], double dt) {
  put(res, transforms::quat_to_vel(quat(q), dt));
}
void tc_sub_quat(double res[3], const double qa[4], const double qb[4]) {
  put(res, transforms::sub_quat(quat(qa), quat(qb)));
}
void tc_deriv_quat(double res[4], const double q[4], const double vel[3]) {
  put(res, transforms::deriv_quat(quat(q), vec(vel)));
}
void tc_quat_log(double res[3], const double q[4]) { put(res, transforms::quat_log(quat(q))); }
void tc_angular_distance(double res[1], const double a[4], const double b[4]) {
  res[0] = transforms::angular_distance(quat(a), quat(b));
}

}  // extern "C"
