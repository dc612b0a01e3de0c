// The one place our types meet Eigen's. Eigen's quaternion has two orders:
//
//   Eigen::Quaterniond(w, x, y, z)   the CONSTRUCTOR is scalar-first, like ours;
//   q.coeffs() == [x, y, z, w]       the STORAGE is scalar-last.
//
// So a bare double[4] is wrong one way or the other depending on which door
// it goes through. Every crossing here goes through our named order functions
// (to_xyzw / from_xyzw) and Eigen's storage (coeffs()), never through the
// constructor with an array: then the order is written once, in a name.
// differential/test/eigen_adapter_test.cc checks both directions against known
// values, and that a deliberately swapped adapter would be caught.
//
// Matrices: Mat3 is row-major, Eigen::Matrix3d column-major by default; the
// crossing maps the row-major storage explicitly.
//
// Like the MuJoCo adapter this calls nothing in the toolkit (only its types
// and their inline members), so a test can link any toolkit build.
#pragma once

#include <array>
#include <span>

#include <Eigen/Geometry>

#include "transforms/quaternion.h"
#include "transforms/vector.h"

namespace transforms::eigen {

/// Our [w, x, y, z] quaternion as Eigen's, through its [x, y, z, w] storage.
inline Eigen::Quaterniond to_eigen(const Quaternion& q) {
  const std::array<double, 4> xyzw = to_xyzw(q);
  Eigen::Quaterniond e;
  e.coeffs() = Eigen::Map<const Eigen::Vector4d>(xyzw.data());
  return e;
}

/// Eigen's quaternion as ours, reading its [x, y, z, w] storage.
inline Quaternion from_eigen(const Eigen::Quaterniond& e) {
  const Eigen::Vector4d xyzw = e.coeffs();
  return from_xyzw(std::span<const double, 4>(xyzw.data(), 4));
}

inline Eigen::Vector3d to_eigen(const Vec3& v) { return Eigen::Vector3d(v.x, v.y, v.z); }

inline Vec3 from_eigen(const Eigen::Vector3d& v) { return Vec3{v.x(), v.y(), v.z()}; }

/// Our row-major Mat3 as Eigen's (column-major) Matrix3d: element (r, c) to (r, c).
inline Eigen::Matrix3d to_eigen(const Mat3& m) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.row_major().data());
}

/// Eigen's Matrix3d as our row-major Mat3: element (r, c) to (r, c).
inline Mat3 from_eigen(const Eigen::Matrix3d& m) {
  Mat3 result;
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(result.m.data()) = m;
  return result;
}

/// A rigid transform a_from_b (rotation q, translation t) as an Eigen isometry:
/// p_a = T * p_b. Built from Eigen's own quaternion-to-matrix.
inline Eigen::Isometry3d to_isometry(const Quaternion& rotation, const Vec3& translation) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = to_eigen(rotation).toRotationMatrix();
  t.translation() = to_eigen(translation);
  return t;
}

}  // namespace transforms::eigen
