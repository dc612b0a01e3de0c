// The little arithmetic the input generators need, written here and not taken
// from the toolkit: the toolkit under test may be a deliberately broken copy,
// and a broken normalize must not also bend the inputs it is tested on.
// Nothing in differential/support calls a toolkit function (only its types
// and their constexpr members), which the support_link_check test enforces.
#pragma once

#include <cmath>

#include "transforms/quaternion.h"
#include "transforms/vector.h"

namespace transforms::diff::own {

inline double length(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

inline double length(const Quaternion& q) {
  return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
}

/// Largest absolute component (the max norm); the harness's error metric.
inline double max_abs(const Vec3& v) {
  return std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z)));
}

inline Vec3 scaled(const Vec3& v, double s) { return Vec3{s * v.x, s * v.y, s * v.z}; }

inline Quaternion scaled(const Quaternion& q, double s) {
  return Quaternion{s * q.w, s * q.x, s * q.y, s * q.z};
}

/// q / |q| for a q known to be far from zero.
inline Quaternion unit(const Quaternion& q) { return scaled(q, 1.0 / length(q)); }
inline Vec3 unit(const Vec3& v) { return scaled(v, 1.0 / length(v)); }

inline Quaternion negated(const Quaternion& q) { return Quaternion{-q.w, -q.x, -q.y, -q.z}; }

/// The Hamilton product, for building input pairs (qb = qa * delta).
inline Quaternion hamilton(const Quaternion& a, const Quaternion& b) {
  return Quaternion{a.w * b.w - (a.x * b.x + a.y * b.y + a.z * b.z),
                    a.w * b.x + b.w * a.x + (a.y * b.z - a.z * b.y),
                    a.w * b.y + b.w * a.y + (a.z * b.x - a.x * b.z),
                    a.w * b.z + b.w * a.z + (a.x * b.y - a.y * b.x)};
}

/// [cos(angle/2), sin(angle/2) axis] for a unit axis.
inline Quaternion about_axis(const Vec3& axis, double angle) {
  const double s = std::sin(0.5 * angle);
  return Quaternion{std::cos(0.5 * angle), s * axis.x, s * axis.y, s * axis.z};
}

/// The rotation matrix of a unit quaternion, row-major, from the homogeneous
/// form (w^2 + x^2 - y^2 - z^2 on the diagonal): a different expansion from the
/// toolkit's 1 - 2(y^2 + z^2).
inline Mat3 matrix_of(const Quaternion& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  return Mat3{{w * w + x * x - y * y - z * z, 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),  //
               2.0 * (x * y + w * z), w * w - x * x + y * y - z * z, 2.0 * (y * z - w * x),  //
               2.0 * (x * z - w * y), 2.0 * (y * z + w * x), w * w - x * x - y * y + z * z}};
}

/// Row-major matrix product (for rotations that are orthonormal only to rounding).
inline Mat3 product(const Mat3& a, const Mat3& b) {
  Mat3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
  }
  return r;
}

}  // namespace transforms::diff::own
