// The exponential map and what is built on it: rotation vectors, slerp,
// the angle between two rotations. What users of Eigen, Sophus and scipy reach
// for beyond MuJoCo's set.
//
// A rotation vector r = angle * axis (scipy's "rotvec", Sophus' tangent).
#pragma once

#include "transforms/quaternion.h"
#include "transforms/vector.h"

namespace transforms {

/// The unit quaternion of rotation vector r: [cos(|r|/2), sin(|r|/2) r/|r|].
/// [promise: lie.exp] Exact and smooth at r = 0 (a Taylor series is used below
/// a small angle). [promise: lie.exp_small] Any finite r, subnormal to DBL_MAX
/// components (|r| may exceed DBL_MAX); the result is unit to rounding.
/// [promise: lie.exp_full_range]
/// Error at most error_bound::kQuatExp eps (accuracy.h; lib/results/accuracy.md).
Quaternion quat_exp(const Vec3& rotation_vector);

/// The rotation vector of a unit quaternion, with angle in [0, pi]: q and -q
/// give the same answer. [promise: lie.log_range_sign] Inverse of quat_exp for
/// angles below pi. [promise: lie.log_inverts_exp] At exactly pi the axis sign
/// is that of q's vector part. [promise: lie.log_at_pi] Accurate for tiny
/// rotations too (a vector part of 1e-300 is not rounded to zero).
/// [promise: lie.log_tiny] Precondition: q unit (checked in debug builds).
/// [promise: lie.debug_checks]
/// Error at most error_bound::kQuatLog eps (accuracy.h; lib/results/accuracy.md).
Vec3 quat_log(const Quaternion& q);

/// Spherical linear interpolation from a (t = 0) to b (t = 1) along the shorter
/// arc, at constant angular speed: a * exp(t log(a* b)). [promise: lie.slerp] t
/// outside [0, 1] extrapolates. [promise: lie.slerp_extrapolates] Precondition:
/// a, b unit (checked in debug builds). If a and b are exactly opposite
/// rotations (half a turn apart) the shorter arc is not unique and the one of
/// quat_log(a* b) is taken. [promise: lie.slerp_half_turn]
/// Error at most error_bound::kSlerp eps (accuracy.h; lib/results/accuracy.md).
Quaternion slerp(const Quaternion& a, const Quaternion& b, double t);

/// The angle, in [0, pi], of the rotation taking a to b: the shortest-angle
/// distance between two rotations (q and -q are at distance 0).
/// [promise: lie.angular_distance] Computed with atan2, accurate near 0 where
/// acos would lose half the digits. [promise: lie.angular_distance_small]
/// Precondition: a, b unit (checked in debug builds).
/// Error at most error_bound::kAngularDistance eps (accuracy.h; lib/results/accuracy.md).
double angular_distance(const Quaternion& a, const Quaternion& b);

}  // namespace transforms
