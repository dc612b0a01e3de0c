#include "transforms/lie.h"

#include <cmath>

#include "lie_internal.h"
#include "norm.h"
#include "transforms/detail/assert.h"

namespace transforms {

Quaternion quat_exp(const Vec3& r) {
  // The half angle |r| / 2 is the norm of r / 2: exact halving, so for
  // ordinary r it is bit for bit 0.5 |r|, and for finite r it never overflows
  // (|r| itself may exceed DBL_MAX). The norm is the scaled one, so neither
  // end of the range breaks it.
  const double half = detail::stable_norm((0.5 * r).to_array());  // norm(), inline
  // sin(half) / (2 half) -> 1/2 as the angle -> 0. Computing it directly is
  // accurate for any angle that is not tiny; below kSeriesAngle (on the half
  // angle: kSeriesAngle / 2) use the Taylor series 1/2 - angle^2/48 =
  // 1/2 - half^2/12; its first omitted term, angle^4/3840, is below 1e-27
  // there, far under one ulp of 1/2. (The forms are bit for bit the same as
  // sin(angle/2)/angle and 1/2 - angle^2/48: the factors of 2 are exact.)
  constexpr double kSeriesAngle = 1e-6;
  // sin and cos of the one argument on one path, so that GCC makes them one
  // sincos call (sin only on the else path below made it two calls: with the
  // norm called out of line, 0.57x the Eigen user's AngleAxisd(|r|, r / |r|)).
  const double sin_half = std::sin(half), cos_half = std::cos(half);
  double sin_half_over_angle;
  if (half < 0.5 * kSeriesAngle) {
    sin_half_over_angle = 0.5 - half * half / 12.0;
  } else {
    sin_half_over_angle = 0.5 * (sin_half / half);
  }
  return Quaternion{cos_half, sin_half_over_angle * r.x, sin_half_over_angle * r.y,
                    sin_half_over_angle * r.z};
}

namespace detail {

// quat_log without its door check: frame_log (se3.cc) calls it on a rotation
// the library made, which may be just beyond kUnitNormTolerance (a product of
// two that are each just within it). Only the public function's inputs are
// checked. (slerp evaluates the same log inline, fused with its exp.)
Vec3 log_of(const Quaternion& q) {
  // q and -q are one rotation; take the one with w >= 0 so the angle
  // 2 atan2(|u|, w) lands in [0, pi]. The sign is a multiplier (exact), not a
  // branch around a call to quat_negate: random input mispredicts half the
  // time (that form ran at 0.66x mju_quat2Vel).
  const double sign = q.w < 0.0 ? -1.0 : 1.0;
  const Quaternion p{sign * q.w, sign * q.x, sign * q.y, sign * q.z};
  const Vec3 u = p.vec();
  const double sin_half = detail::stable_norm(u.to_array());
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
  // a* b: quat_multiply(quat_conjugate(a), b) written out, bit for bit.
  const Quaternion a_to_b{a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z,
                          a.w * b.x - a.x * b.w - a.y * b.z + a.z * b.y,
                          a.w * b.y + a.x * b.z - a.y * b.w - a.z * b.x,
                          a.w * b.z - a.x * b.y + a.y * b.x - a.z * b.w};
  // a exp(t log(a_to_b)), with log and exp fused: for a_to_b = [w, v] on the
  // shorter arc (sign = the sign of w, as log_of takes it), log is
  // (2 theta / |v|) sign v with theta = atan2(|v|, |w|), and exp of t times
  // that is [cos(t theta), sin(t theta) / |v| sign v]. One norm, one atan2,
  // one sin and cos, one division, no calls: quat_log then quat_exp, and the
  // products called, took two scaled norms, two divisions and three calls
  // more (0.30x Eigen's slerp). sin(t theta) / |v| is accurate at any angle
  // (sin and atan2 are relatively accurate for tiny arguments: the ratio
  // tends to t / |w|).
  const double sign = a_to_b.w < 0.0 ? -1.0 : 1.0;
  const double sin_half = detail::stable_norm(a_to_b.vec().to_array());
  // a_to_b is the identity: there is no arc, every t gives a.
  if (sin_half == 0.0) return a;
  const double half = std::atan2(sin_half, sign * a_to_b.w);
  const double step = t * half;
  const double scale = sign * (std::sin(step) / sin_half);
  const double ew = std::cos(step), ex = scale * a_to_b.x, ey = scale * a_to_b.y,
               ez = scale * a_to_b.z;
  // a e, quat_multiply's expression written out.
  return Quaternion{a.w * ew - a.x * ex - a.y * ey - a.z * ez,
                    a.w * ex + a.x * ew + a.y * ez - a.z * ey,
                    a.w * ey - a.x * ez + a.y * ew + a.z * ex,
                    a.w * ez + a.x * ey - a.y * ex + a.z * ew};
}

double angular_distance(const Quaternion& a, const Quaternion& b) {
  TRANSFORMS_ASSERT_UNIT(a);
  TRANSFORMS_ASSERT_UNIT(b);
  // d = a* b, quat_multiply(quat_conjugate(a), b) written out (no calls).
  const double w = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
  const Vec3 v{a.w * b.x - a.x * b.w - a.y * b.z + a.z * b.y,
               a.w * b.y + a.x * b.z - a.y * b.w - a.z * b.x,
               a.w * b.z - a.x * b.y + a.y * b.x - a.z * b.w};
  // 2 acos(|w|) loses half its digits near 0 (acos is flat at 1); atan2 of the
  // vector part's length against |w| keeps them all. The length is norm()'s
  // scaled norm inlined (norm.h), not a call.
  return 2.0 * std::atan2(detail::stable_norm(v.to_array()), std::fabs(w));
}

}  // namespace transforms
