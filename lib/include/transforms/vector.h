// Vec3: the toolkit's 3-vector. (Mat3, the row-major 3x3 matrix, has its own
// header, mat3.h; it is included at the bottom so that code which reached Mat3
// through this header still compiles.)
#pragma once

#include <array>
#include <span>

#include "transforms/result.h"

namespace transforms {

/// A 3-vector. A point, a direction or an angular velocity: the name of the
/// variable says which, and in which frame (p_world, v_tee, ...).
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  /// Reads three doubles in x, y, z order.
  static constexpr Vec3 from_array(std::span<const double, 3> xyz) {
    return Vec3{xyz[0], xyz[1], xyz[2]};
  }
  /// Writes x, y, z into an array. [promise: vec.array_order]
  constexpr std::array<double, 3> to_array() const { return {x, y, z}; }

  friend constexpr bool operator==(const Vec3&, const Vec3&) = default;
};

constexpr Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
constexpr Vec3 operator*(const Vec3& a, double s) { return {s * a.x, s * a.y, s * a.z}; }

/// Dot product. [promise: vec.dot]
/// Error at most error_bound::kDot eps (accuracy.h; lib/results/accuracy.md).
constexpr double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

/// Cross product a x b (right-handed). [promise: vec.cross]
/// Error at most error_bound::kCross eps (accuracy.h; lib/results/accuracy.md).
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// Euclidean length, accurate for any finite v, subnormal to DBL_MAX
/// components: it is infinite only when |v| itself exceeds DBL_MAX.
/// [promise: vec.norm_full_range] (The plain sqrt(x^2 + y^2 + z^2), bit for bit
/// mju_norm3's, for |v| in [2^-500, 2^500]; exactly rescaled outside.)
/// [promise: vec.norm_plain_formula] NaN in, NaN out. [promise: vec.norm_nan]
/// Error at most error_bound::kNorm eps (accuracy.h; lib/results/accuracy.md).
double norm(const Vec3& v);

/// v / |v|, with MuJoCo's mju_normalize3 rule for tiny input: a vector shorter
/// than kMinNorm becomes (1, 0, 0). [promise: vec.normalize3_tiny_x] Any other
/// finite v gives its direction, even beyond |v| = DBL_MAX.
/// [promise: vec.normalize3_full_range] Non-finite input propagates (NaN in,
/// NaN out); use normalize3_checked to reject it. [promise: vec.normalize3_nan]
/// Error at most error_bound::kNormalize eps (accuracy.h; lib/results/accuracy.md).
Vec3 normalize3(const Vec3& v);

/// v / |v|, or an Error (kZeroNorm, kNonFinite) naming the input.
/// [promise: vec.normalize3_checked_errors]
Result<Vec3> normalize3_checked(const Vec3& v);

}  // namespace transforms

// Source compatibility: Mat3 lived here before it had its own header.
#include "transforms/mat3.h"  // IWYU pragma: export
