// Laws of the kinematics unit (kinematics.h): angular velocities and
// quaternion differences invert the exponential map, integration matches
// it, and the time derivative of a unit quaternion is tangent to the sphere.
// Angular velocities are in the body frame, as in MuJoCo: q integrates to
// q exp(w dt).
#include "harness/property.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "generators/all.h"
#include "transforms/kinematics.h"
#include "transforms/quaternion.h"

namespace transforms::properties {
namespace {

/// quat_to_vel(exp(r), dt) against r / dt, relative to |r| / dt: a log like
/// quat_log's (~8 eps), then a division by dt (1 ulp); exp ~4 eps. (exp,
/// here and below, is our own: the turn by |r| about r / |r|.)
constexpr double kVelocityTol = 6 * kEps;

/// sub_quat(qb exp(r), qb) against r, absolute (radians): the product qb
/// exp(r) is ~4 eps off in every component whatever |r| is, and qb* of it
/// another ~4 eps; log of that doubles the vector part's error. A relative
/// bound would be dishonest for tiny r.
constexpr double kDifferenceTol = 12 * kEps;

/// quat_integrate(q, r / dt, dt) against q exp(r) up to sign: |r / dt| dt
/// rounds the angle (~2 eps of it), normalizing the axis ~2 eps, sin/cos
/// and the product ~6 eps.
constexpr double kIntegrateTol = 6 * kEps;

/// |dq/dt| against |w| / 2, relative to |w|: |q (0, w)| = |q| |w| exactly in
/// arithmetic; four-term sums and our norms add ~3 eps of |w|.
constexpr double kSpeedTol = 4 * kEps;

/// How far |quat_to_vel(q, dt)| dt may pass pi, relative to pi: the angle
/// itself is at most pi (atan2 rounds to within an ulp of it), and the unit
/// axis' length, the division by dt and our multiplication by it add ~4 eps.
constexpr double kHalfTurnTol = 8 * kEps;

/// q . dq/dt against 0, relative to |w|: 1/2 q (0, w) is four-term sums
/// (~1 eps of |w| each), and the dot product with q cancels to ~2 eps of |w|.
constexpr double kTangentTol = 2 * kEps;

// Cannot catch the wrap for w < 0 (exp gives w >= 0; next law).
TRANSFORMS_PROPERTY(QuatToVel, InvertsExp, (const RotationVector& r, const TimeStep& step)) {
  const Quaternion q = exp_of(r.r);
  const Vec3 vel = quat_to_vel(q, step.dt);
  const Vec3 expected = (1.0 / step.dt) * r.r;
  REQUIRE_WITHIN("max |quat_to_vel(exp(r), dt) - r / dt|", max_abs_diff(vel, expected),
                 kVelocityTol * length(r.r) / step.dt, [&] {
                   return "quat_to_vel = " + vector_token(vel) +
                          "\nr / dt      = " + vector_token(expected);
                 });
}

// checks: kin.vel_short_way
TRANSFORMS_PROPERTY(QuatToVel, NeverTurnsMoreThanHalfATurn,
                    (const Quaternion& q, const TimeStep& step)) {
  // q and -q are one rotation: the velocity that reaches it in dt takes the
  // short way round, an angle of at most pi.
  const Vec3 vel = quat_to_vel(q, step.dt);
  const double angle = length(vel) * step.dt;
  REQUIRE_WITHIN("how far |quat_to_vel(q, dt)| dt exceeds pi", std::max(0.0, angle - kPi),
                 kHalfTurnTol * kPi, [&] {
                   return "quat_to_vel(q, dt) = " + vector_token(vel) + ", angle " +
                          number_token(angle);
                 });
}

// checks: kin.sub_quat
TRANSFORMS_PROPERTY(SubQuat, InvertsExpOnTheRight,
                    (const Quaternion& qb, const RotationVector& r)) {
  // qb exp(r) "minus" qb, in qb's local frame, is r.
  const Quaternion qa = hamilton(qb, exp_of(r.r));
  const Vec3 difference = sub_quat(qa, qb);
  REQUIRE_WITHIN("max |sub_quat(qb exp(r), qb) - r|", max_abs_diff(difference, r.r), kDifferenceTol,
                 [&] { return "sub_quat = " + vector_token(difference); });
}

// checks: kin.integrate
TRANSFORMS_PROPERTY(QuatIntegrate, MatchesExponential,
                    (const Quaternion& q, const RotationVector& r, const TimeStep& step)) {
  // Turning at body rate r / dt for dt seconds is q exp(r).
  const Quaternion integrated = quat_integrate(q, (1.0 / step.dt) * r.r, step.dt);
  const Quaternion expected = hamilton(q, exp_of(r.r));
  REQUIRE_WITHIN("max |quat_integrate(q, r / dt, dt) -+ q exp(r)|",
                 rotation_diff(integrated, expected), kIntegrateTol, [&] {
                   return "integrated = " + quaternion_token(integrated) +
                          "\nq exp(r)   = " + quaternion_token(expected);
                 });
}

// Cannot catch a wrong factor (next law).
TRANSFORMS_PROPERTY(DerivQuat, IsTangentToTheUnitSphere, (const Quaternion& q, const Vec3& w)) {
  // |q| = 1 for all time means d|q|^2/dt = 2 q . dq/dt = 0.
  const Quaternion dq = deriv_quat(q, w);
  const double radial = q.w * dq.w + q.x * dq.x + q.y * dq.y + q.z * dq.z;
  REQUIRE_WITHIN("|q . dq/dt|", std::fabs(radial), kTangentTol * length(w),
                 [&] { return "dq/dt = " + quaternion_token(dq); });
}

TRANSFORMS_PROPERTY(DerivQuat, NormIsHalfTheAngularSpeed, (const Quaternion& q, const Vec3& w)) {
  // dq/dt = 1/2 q (0, w), and |q| = 1: its length is |w| / 2.
  const Quaternion dq = deriv_quat(q, w);
  REQUIRE_WITHIN("| |dq/dt| - |w| / 2 |", std::fabs(length(dq) - 0.5 * length(w)),
                 kSpeedTol * length(w), [&] { return "dq/dt = " + quaternion_token(dq); });
}

// checks: kin.mul_quat_axis
TRANSFORMS_PROPERTY(MulQuatAxis, MatchesProductWithPureQuaternion,
                    (const Quaternion& q, const Vec3& v)) {
  // Exact: the same Hamilton product, with a zero scalar part.
  const Quaternion got = mul_quat_axis(q, v);
  const Quaternion expected = quat_multiply(q, Quaternion{0.0, v.x, v.y, v.z});
  REQUIRE_WITHIN("max |mul_quat_axis(q, v) - q (0, v)|", max_abs_diff(got, expected), kExact,
                 [&] { return "mul_quat_axis = " + quaternion_token(got); });
}

// ---- the whole double range and the exact values the docs promise (issue 15) --------

/// quat_to_vel / sub_quat of a tiny turn against the turn, relative to its
/// angle: our turn is cos, sin (1 ulp each) times our r / |r| (~2 eps); the
/// library's norm, atan2 and angle / |u| times u add ~3 eps.
constexpr double kTinyTurnTol = 8 * kEps;

/// quat_integrate(I, vel, angle / |vel|) against our turn by that angle about
/// vel / |vel|, component-wise: the angle is rounded twice (our division, the
/// library's product, ~2 eps of it), sin and cos ~1 ulp each, our direction
/// and the library's ~2 eps each, the final normalize ~1.5 eps.
constexpr double kAnyVelocityTol = 8 * kEps;

// quat_to_vel's doc: the axis is u / |u| however short u is, "a turn of 1e-200
// keeps its axis" (it took +x below 1e-15, and gave 0 below ~1e-162, before
// issue 15). Cannot tell the two axes apart for a turn below ~1e-323.
// checks: kin.vel_tiny_axis
TRANSFORMS_PROPERTY(QuatToVel, KeepsTheAxisOfTinyTurns, (const TinyRotationVector& r)) {
  const double angle = safe_length(r.r);
  const Quaternion q = turn(unit(r.r), angle);
  const Vec3 got = quat_to_vel(q, 1.0);
  REQUIRE_WITHIN(
      "max |quat_to_vel(turn(r), 1) - r|", max_abs_diff(got, r.r),
      kTinyTurnTol * angle + kSubnormalSteps,
      [&] { return "turn(r) = " + quaternion_token(q) + "\nquat_to_vel = " + vector_token(got); });
}

// sub_quat's doc: its axis is that of quat_to_vel, so a tiny difference keeps
// its axis too. (qb is the identity, so that qb exp(r) is exact: for another
// qb a difference of 1e-200 does not survive the rounding of the product.)
TRANSFORMS_PROPERTY(SubQuat, KeepsTheAxisOfTinyDifferences, (const TinyRotationVector& r)) {
  const double angle = safe_length(r.r);
  const Quaternion qa = turn(unit(r.r), angle);
  const Vec3 got = sub_quat(qa, Quaternion::identity());
  REQUIRE_WITHIN("max |sub_quat(turn(r), I) - r|", max_abs_diff(got, r.r),
                 kTinyTurnTol * angle + kSubnormalSteps, [&] {
                   return "turn(r) = " + quaternion_token(qa) + "\nsub_quat = " + vector_token(got);
                 });
}

// quat_to_vel's doc: for q = identity the result is exactly zero, for every
// dt != 0 (subnormal to 1e300, either sign).
// checks: kin.vel_identity_zero
TRANSFORMS_PROPERTY(QuatToVel, IdentityIsExactlyZero, (const FullRangeScale& dt)) {
  const Vec3 got = quat_to_vel(Quaternion::identity(), dt.s);
  require(got == Vec3{0.0, 0.0, 0.0},
          [&] { return "quat_to_vel(I, dt) = " + vector_token(got) + ", not exactly zero"; });
}

// quat_integrate's doc: vel == 0 returns normalize(q), whatever the scale,
// infinite included (it was NaN for an infinite scale before issue 15), for
// any finite q. Bit for bit: nothing is computed but normalize(q).
// checks: kin.integrate_zero_vel
TRANSFORMS_PROPERTY(QuatIntegrate, ZeroVelocityIsExactlyNormalize,
                    (const FullRangeQuaternion& q, const FullRangeScale& scale)) {
  const Quaternion expected = normalize(q.q);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (const double s : {scale.s, kInf, -kInf}) {
    const Quaternion got = quat_integrate(q.q, Vec3{0.0, 0.0, 0.0}, s);
    require(got == expected, [&] {
      return "scale " + number_token(s) +
             ": quat_integrate(q, 0, scale) = " + quaternion_token(got) +
             "\nnormalize(q) = " + quaternion_token(expected);
    });
  }
}

// quat_integrate's doc: any other finite vel turns about vel / |vel| by
// scale |vel|, however short or long vel is ({1e200, 0, 0} for 1e-200 s is
// 1 rad about +x; it was NaN, or +x below 1e-15, before issue 15): tiny vel
// times huge scale, huge vel times tiny scale. Cannot reach a vel whose
// angle / |vel| is not finite (|vel| subnormal below angle / DBL_MAX).
// checks: kin.integrate_axis_any_length
TRANSFORMS_PROPERTY(QuatIntegrate, TurnsAboutAnyVelocityByItsAngle,
                    (const FullRangeVec3& vel, const Yaw& yaw)) {
  const double speed = safe_length(vel.v);
  const double angle = std::fmod(yaw.radians(), 3.0);  // within (-3, 3): no wrap past pi
  const double scale = angle / speed;
  if (speed == 0.0 || !std::isfinite(scale)) return;
  const Quaternion got = quat_integrate(Quaternion::identity(), vel.v, scale);
  const Quaternion expected = turn(unit(vel.v), angle);
  REQUIRE_WITHIN("max |quat_integrate(I, vel, angle / |vel|) - turn|", max_abs_diff(got, expected),
                 kAnyVelocityTol, [&] {
                   return "scale = " + number_token(scale) +
                          "\nquat_integrate = " + quaternion_token(got) +
                          "\nexpected = " + quaternion_token(expected);
                 });
}

}  // namespace
}  // namespace transforms::properties
