// The one place our types meet ceres' rotation.h (header-only use). Ceres'
// conventions, stated once:
//
//   quaternion   double[4], q[0] the SCALAR: [w, x, y, z], our order (ceres
//                fixes it at the top of rotation.h, as we do).
//   angle-axis   double[3], angle * axis: our rotation vector.
//   matrices     COLUMN-major by default (AngleAxisToRotationMatrix,
//                RotationMatrixToQuaternion, RotationMatrixToAngleAxis take a
//                bare pointer as column-major), but QuaternionToRotation and
//                EulerAnglesToRotationMatrix write ROW-major. Every matrix
//                here crosses through an explicit RowMajorAdapter3x3, so the
//                layout is named at each call and matches our Mat3.
//   Euler        EulerAnglesToRotationMatrix takes DEGREES, euler[0..2] about
//                x, y, z, R = Rz Ry Rx: our extrinsic "xyz" (rpy_to_quat).
//
// Like the other adapters this calls nothing in the toolkit (only its types).
#pragma once

#include <array>
#include <span>

#include <ceres/rotation.h>

#include "transforms/quaternion.h"
#include "transforms/vector.h"

namespace transforms::ceres_adapter {

/// Ours as ceres' [w, x, y, z] array (the same order, named anyway).
inline std::array<double, 4> to_ceres(const Quaternion& q) { return to_wxyz(q); }
inline Quaternion from_ceres(const std::array<double, 4>& q) {
  return from_wxyz(std::span<const double, 4>(q));
}
inline std::array<double, 3> to_ceres(const Vec3& v) { return v.to_array(); }
inline Vec3 from_ceres(const std::array<double, 3>& v) {
  return Vec3::from_array(std::span<const double, 3>(v));
}

inline Quaternion angle_axis_to_quaternion(const Vec3& r) {
  const std::array<double, 3> in = to_ceres(r);
  std::array<double, 4> q{};
  ceres::AngleAxisToQuaternion(in.data(), q.data());
  return from_ceres(q);
}

inline Vec3 quaternion_to_angle_axis(const Quaternion& q) {
  const std::array<double, 4> in = to_ceres(q);
  std::array<double, 3> r{};
  ceres::QuaternionToAngleAxis(in.data(), r.data());
  return from_ceres(r);
}

inline Quaternion quaternion_product(const Quaternion& a, const Quaternion& b) {
  const std::array<double, 4> ca = to_ceres(a), cb = to_ceres(b);
  std::array<double, 4> ab{};
  ceres::QuaternionProduct(ca.data(), cb.data(), ab.data());
  return from_ceres(ab);
}

inline Vec3 unit_quaternion_rotate_point(const Quaternion& q, const Vec3& p) {
  const std::array<double, 4> cq = to_ceres(q);
  const std::array<double, 3> cp = to_ceres(p);
  std::array<double, 3> out{};
  ceres::UnitQuaternionRotatePoint(cq.data(), cp.data(), out.data());
  return from_ceres(out);
}

inline Mat3 quaternion_to_rotation(const Quaternion& q) {
  const std::array<double, 4> cq = to_ceres(q);
  Mat3 r;
  ceres::QuaternionToRotation(cq.data(), ceres::RowMajorAdapter3x3(r.m.data()));
  return r;
}

inline Quaternion rotation_matrix_to_quaternion(const Mat3& r) {
  std::array<double, 4> q{};
  ceres::RotationMatrixToQuaternion(ceres::RowMajorAdapter3x3(r.m.data()), q.data());
  return from_ceres(q);
}

inline Mat3 angle_axis_to_rotation_matrix(const Vec3& r) {
  const std::array<double, 3> in = to_ceres(r);
  Mat3 m;
  ceres::AngleAxisToRotationMatrix(in.data(), ceres::RowMajorAdapter3x3(m.m.data()));
  return m;
}

inline Vec3 rotation_matrix_to_angle_axis(const Mat3& m) {
  std::array<double, 3> r{};
  ceres::RotationMatrixToAngleAxis(ceres::RowMajorAdapter3x3(m.m.data()), r.data());
  return from_ceres(r);
}

/// R = Rz(z) Ry(y) Rx(x), angles in degrees (ceres' convention).
inline Mat3 euler_degrees_to_rotation_matrix(const Vec3& xyz_degrees) {
  const std::array<double, 3> in = to_ceres(xyz_degrees);
  Mat3 m;
  ceres::EulerAnglesToRotationMatrix(in.data(), ceres::RowMajorAdapter3x3(m.m.data()));
  return m;
}

}  // namespace transforms::ceres_adapter
