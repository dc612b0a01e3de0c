// Quaternion: the toolkit's rotation type.
//
// CONVENTION, fixed here once for the whole project:
//   a quaternion is [w, x, y, z], SCALAR FIRST, as in MuJoCo (mjtNum quat[4]).
//   w is the scalar part; (x, y, z) the vector part. A unit quaternion
//   q = [cos(t/2), sin(t/2) * axis] rotates by angle t about axis, right-handed.
//   Multiplication is the Hamilton product (i*j = k).
//
// Eigen (coeffs()), ROS, rerun and scipy store [x, y, z, w]. Four numbers in
// the wrong order still make a valid unit quaternion, so nothing fails: the
// rotation is simply wrong (the chapter's bug #1). Every crossing therefore goes
// through a function whose name says the order: from_wxyz / to_wxyz for
// MuJoCo-ordered arrays, from_xyzw / to_xyzw for the others. No constructor
// takes an array.
#pragma once

#include <array>
#include <span>

#include "transforms/result.h"
#include "transforms/vector.h"

namespace transforms {

/// A quaternion [w, x, y, z]. Default-constructed, it is the identity rotation.
/// [promise: quat.default_identity] Most functions need a *unit* quaternion;
/// each one's doc says so and what it does with any other.
struct Quaternion {
  double w = 1.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  static constexpr Quaternion identity() { return Quaternion{}; }

  /// The vector (imaginary) part (x, y, z).
  constexpr Vec3 vec() const { return {x, y, z}; }

  friend constexpr bool operator==(const Quaternion&, const Quaternion&) = default;
};

/// Reads a scalar-first array [w, x, y, z] (MuJoCo's order). [promise: quat.from_wxyz]
constexpr Quaternion from_wxyz(std::span<const double, 4> wxyz) {
  return Quaternion{wxyz[0], wxyz[1], wxyz[2], wxyz[3]};
}
/// Reads a scalar-last array [x, y, z, w] (Eigen's coeffs(), ROS, rerun, scipy).
/// [promise: quat.from_xyzw]
constexpr Quaternion from_xyzw(std::span<const double, 4> xyzw) {
  return Quaternion{xyzw[3], xyzw[0], xyzw[1], xyzw[2]};
}
/// Writes [w, x, y, z] (MuJoCo's order). [promise: quat.to_wxyz]
constexpr std::array<double, 4> to_wxyz(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }
/// Writes [x, y, z, w] (Eigen's coeffs(), ROS, rerun, scipy). [promise: quat.to_xyzw]
constexpr std::array<double, 4> to_xyzw(const Quaternion& q) { return {q.x, q.y, q.z, q.w}; }

/// Hamilton product a * b. As rotations, b is applied first, then a:
/// rotate_vector(a * b, v) == rotate_vector(a, rotate_vector(b, v)).
/// [promise: quat.multiply_b_first] Not commutative. Any input; the norm of the
/// result is |a| |b|. [promise: quat.multiply_norm]
/// Error at most error_bound::kQuatMultiply eps (accuracy.h; lib/results/accuracy.md).
Quaternion quat_multiply(const Quaternion& a, const Quaternion& b);

/// Conjugate [w, -x, -y, -z]. For a unit quaternion this is the inverse
/// rotation. (MuJoCo calls this mju_negQuat; it does not negate w.) [promise: quat.conjugate]
/// Exact: no rounding (error_bound::kExact, accuracy.h).
Quaternion quat_conjugate(const Quaternion& q);

/// All four components negated: -q. As a rotation, identical to q (the double
/// cover); as a quaternion, the antipode. [promise: quat.negate] Not the same as the conjugate.
/// Exact: no rounding (error_bound::kExact, accuracy.h).
Quaternion quat_negate(const Quaternion& q);

/// Euclidean norm sqrt(w^2 + x^2 + y^2 + z^2), accurate for any finite q (no
/// overflow or underflow of the squares; see norm in vector.h). [promise: quat.norm_full_range]
/// NaN in, NaN out. [promise: quat.norm_nan]
/// Error at most error_bound::kNorm eps (accuracy.h; lib/results/accuracy.md).
double quat_norm(const Quaternion& q);

/// Four-term dot product; for unit quaternions, cos(half the angle between them)
/// up to sign. [promise: quat.dot]
/// Error at most error_bound::kDot eps (accuracy.h; lib/results/accuracy.md).
double quat_dot(const Quaternion& a, const Quaternion& b);

/// q / |q|, with mju_normalize4's rule for tiny input: a quaternion with norm
/// below kMinNorm becomes the identity. [promise: quat.normalize_tiny_identity]
/// Non-finite input propagates (NaN in, NaN out): use normalize_checked where
/// input may be bad. [promise: quat.normalize_nan]
/// Error at most error_bound::kNormalize eps (accuracy.h; lib/results/accuracy.md).
Quaternion normalize(const Quaternion& q);

/// q / |q|, or an Error: kNonFinite if a component is NaN or infinite,
/// kZeroNorm if |q| < kMinNorm. [promise: quat.normalize_checked_errors] Never returns NaN.
/// [promise: quat.normalize_checked_no_nan]
Result<Quaternion> normalize_checked(const Quaternion& q);

/// True if every component is finite and | |q| - 1 | <= kUnitNormTolerance. [promise: quat.is_unit]
bool is_unit(const Quaternion& q);

/// The same rotation with w >= 0 (q or -q), so that equal rotations compare
/// equal component-wise. [promise: quat.canonical_w_nonnegative] For w == 0 the
/// first nonzero of x, y, z is made positive. [promise: quat.canonical_w_zero]
/// Exact: no rounding (error_bound::kExact, accuracy.h).
Quaternion canonical(const Quaternion& q);

}  // namespace transforms
