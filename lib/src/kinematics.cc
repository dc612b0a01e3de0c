#include "transforms/kinematics.h"

#include <array>
#include <cmath>
#include <numbers>

#include "norm.h"
#include "transforms/detail/assert.h"
#include "transforms/rotation.h"
#include "vector_internal.h"

namespace transforms {

// q (0, a): quat_multiply's terms with the zero scalar's dropped, written out
// here rather than called (the call, passing quaternions through memory, ran
// at 0.2x mju_mulQuatAxis; bench/README.md).
Quaternion mul_quat_axis(const Quaternion& q, const Vec3& axis) {
  return Quaternion{-q.x * axis.x - q.y * axis.y - q.z * axis.z,  //
                    q.w * axis.x + q.y * axis.z - q.z * axis.y,   //
                    q.w * axis.y - q.x * axis.z + q.z * axis.x,   //
                    q.w * axis.z + q.x * axis.y - q.y * axis.x};
}

namespace {

constexpr double kPi = std::numbers::pi;

// quat_to_vel without its door check: sub_quat calls it on qb* qa, whose norm
// is |qa| |qb|, so two inputs each within kUnitNormTolerance of unit may give
// a product just beyond it. Only the public functions' inputs are checked.
Vec3 vel_of(const Quaternion& q, double dt) {
  const Vec3 u = q.vec();
  const double sin_half = norm(u);
  // The axis is u / |u| for every nonzero u, however short (mju_quat2Vel
  // takes +x below 1e-15; see kinematics.h). For u = 0 (the identity, or
  // -identity) the axis is arbitrary (+x) and the angle is 0 (or 2 pi,
  // wrapped to 0), so the result is 0.
  const Vec3 axis = detail::direction(u, sin_half);
  // q and -q are the same rotation; for w < 0 the short way round is the
  // other direction: -2 atan2(|u|, -w). Taken that way, not as 2 atan2(|u|, w)
  // - 2 pi (mju_quat2Vel's), a small turn written with w ~ -1 stays accurate:
  // the difference of two numbers near 2 pi keeps only ulp(2 pi) = 9e-16
  // absolute, 1e-4 of a 1e-11 rad turn (lib/results/accuracy.md). One atan2,
  // as before, but where the angle rounds to pi: there (-w / |u| < 1.7e-16)
  // MuJoCo's own test on its rounded angle picks the side, so that a half
  // turn written with w = -6e-17 (cos(pi / 2)) gets MuJoCo's -pi.
  // (copysign: no branch on the sign of w; + 0.0: -identity gives +0.)
  double angle = std::copysign(2.0 * std::atan2(sin_half, std::fabs(q.w)), q.w) + 0.0;
  if (angle == -kPi && !(2.0 * std::atan2(sin_half, q.w) > kPi)) angle = kPi;
  return (angle / dt) * axis;
}

}  // namespace

Vec3 quat_to_vel(const Quaternion& q, double dt) {
  TRANSFORMS_ASSERT_UNIT(q);
  return vel_of(q, dt);
}

Vec3 sub_quat(const Quaternion& qa, const Quaternion& qb) {
  TRANSFORMS_ASSERT_UNIT(qa);
  TRANSFORMS_ASSERT_UNIT(qb);
  // qb * d = qa  =>  d = qb* qa, the difference in qb's local frame.
  return vel_of(quat_multiply(quat_conjugate(qb), qa), 1.0);
}

Quaternion deriv_quat(const Quaternion& q, const Vec3& vel) {
  // q (0, vel), as mul_quat_axis, written out (no call).
  const Quaternion product{-q.x * vel.x - q.y * vel.y - q.z * vel.z,  //
                           q.w * vel.x + q.y * vel.z - q.z * vel.y,   //
                           q.w * vel.y - q.x * vel.z + q.z * vel.x,   //
                           q.w * vel.z + q.x * vel.y - q.y * vel.x};
  return Quaternion{0.5 * product.w, 0.5 * product.x, 0.5 * product.y, 0.5 * product.z};
}

Quaternion quat_integrate(const Quaternion& q, const Vec3& vel, double scale) {
  const double speed = norm(vel);
  // No rotation, whatever the scale (also an infinite one: 0 * inf is NaN).
  if (speed == 0.0) return normalize(q);
  // vel / |vel| for any nonzero vel, however short (mju_quatIntegrate takes
  // +x below 1e-15; see kinematics.h).
  const Vec3 axis = detail::direction(vel, speed);
  // A q of components beyond 2^500 is normalized first, so that the product
  // cannot overflow (normalize would undo its scale anyway); only there.
  const Quaternion base = std::fmax(std::fmax(std::fabs(q.w), std::fabs(q.x)),
                                    std::fmax(std::fabs(q.y), std::fabs(q.z))) > 0x1p500
                              ? normalize(q)
                              : q;
  // The angle scale |vel|. Outside the plain norm's range |vel| itself is
  // rounded (to the subnormal grid, or to infinity beyond DBL_MAX) although
  // the angle may be ordinary ({1e-320, 0, 0} for 1e319 s is not possible,
  // but {1e-310, 0, 0} for 1e309 is not far off): take it as
  // (scale 2^e) |vel 2^-e| there, both scalings exact.
  double angle = scale * speed;
  if (!(speed >= detail::kPlainNormMin && speed <= detail::kPlainNormMax)) [[unlikely]] {
    const std::array<double, 3> c = vel.to_array();
    if (detail::all_finite(c)) {
      const int e = detail::scale_exponent(c);
      angle = std::ldexp(scale, e) * std::sqrt(detail::sum_of_squares(detail::scaled_down(c, e)));
    }
  }
  // Normalize the product, not q, as mju_quatIntegrate 2.2.2 does (bit for
  // bit): a q below kMinNorm then gives the identity, as in MuJoCo, rather
  // than the bare rotation.
  return normalize(quat_multiply(base, axis_angle_to_quat(axis, angle)));
}

}  // namespace transforms
