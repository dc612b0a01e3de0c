#include "transforms/lie.h"

#include <cmath>

#include "lie_internal.h"
#include "transforms/detail/assert.h"

namespace transforms {

Quaternion quat_exp(const Vec3& r) {
  // The half angle |r| / 2 is the norm of r / 2: exact halving, so for
  // ordinary r it is bit for bit 0.5 |r|, and for finite r it never overflows
  // (|r| itself may exceed DBL_MAX). The norm is the scaled one, so neither
  // end of the range breaks it.
  const double half = norm(0.5 * r);
  // sin(half) / (2 half) -> 1/2 as the angle -> 0. Computing it directly is
  // accurate for any angle that is not tiny; below kSeriesAngle (on the half
  // angle: kSeriesAngle / 2) use the Taylor series 1/2 - angle^2/48 =
  // 1/2 - half^2/12; its first omitted term, angle^4/3840, is below 1e-27
  // there, far under one ulp of 1/2. (The forms are bit for bit the same as
  // sin(angle/2)/angle and 1/2 - angle^2/48: the factors of 2 are exact.)
  constexpr double kSeriesAngle = 1e-6;
  double sin_half_over_angle;
  if (half < 0.5 * kSeriesAngle) {
    sin_half_over_angle = 0.5 - half * half / 12.0;
  } else {
    sin_half_over_angle = 0.5 * (std::sin(half) / half);
  }
  return Quaternion{std::cos(half), sin_half_over_angle * r.x, sin_half_over_angle * r.y,
                    sin_half_over_angle * r.z};
}

namespace detail {

// quat_log without its door check: slerp calls it on a* b, whose norm is
// |a| |b|, so two inputs each within kUnitNormTolerance of unit may give a
// product just beyond it. Only the public function's inputs are checked.
Vec3 log_of(const Quaternion& q) {
  // q and -q are one rotation; take the one with w >= 0 so the angle
  // 2 atan2(|u|, w) lands in [0, pi].
  const Quaternion p = q.w < 0.0 ? quat_negate(q) : q;
  const Vec3 u = p.vec();
  const double sin_half = norm(u);
  // The identity has no axis; its rotation vector is zero. Any other u, even
  // a subnormal one (norm() does not underflow), gives an accurate ratio: atan2(s, w) is relatively
  // accurate for tiny s, so angle / s -> 2 / w with no cancellation.
  if (sin_half == 0.0) return Vec3{0.0, 0.0, 0.0};
  const double angle = 2.0 * std::atan2(sin_half, p.w);
  return (angle / sin_half) * u;
}

}  // namespace detail

Vec3 quat_log(const Quaternion& q) {
  TRANSFORMS_ASSERT_UNIT(q);
  return detail::log_of(q);
}

Quaternion slerp(const Quaternion& a, const Quaternion& b, double t) {
  TRANSFORMS_ASSERT_UNIT(a);
  TRANSFORMS_ASSERT_UNIT(b);
  // The rotation from a to b, in a's local frame; quat_log takes its shorter
  // arc (angle <= pi), and scaling the rotation vector by t walks that arc at
  // constant angular speed. Unlike the sin-ratio formula, this has no 0/0 when
  // a and b are nearly equal.
  const Quaternion a_to_b = quat_multiply(quat_conjugate(a), b);
  return quat_multiply(a, quat_exp(t * detail::log_of(a_to_b)));
}

double angular_distance(const Quaternion& a, const Quaternion& b) {
  TRANSFORMS_ASSERT_UNIT(a);
  TRANSFORMS_ASSERT_UNIT(b);
  const Quaternion d = quat_multiply(quat_conjugate(a), b);
  // 2 acos(|w|) loses half its digits near 0 (acos is flat at 1); atan2 of the
  // vector part's length against |w| keeps them all.
  return 2.0 * std::atan2(norm(d.vec()), std::fabs(d.w));
}

}  // namespace transforms
