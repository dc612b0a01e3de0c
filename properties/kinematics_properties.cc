// Laws of the kinematics unit (kinematics.h): angular velocities and
// quaternion differences invert the exponential map, integration matches
// it, and the time derivative of a unit quaternion is tangent to the sphere.
// Angular velocities are in the body frame, as in MuJoCo: q integrates to
// q exp(w dt).
#include "harness/property.h"

#include <algorithm>
#include <cmath>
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

TRANSFORMS_PROPERTY(SubQuat, InvertsExpOnTheRight,
                    (const Quaternion& qb, const RotationVector& r)) {
  // qb exp(r) "minus" qb, in qb's local frame, is r.
  const Quaternion qa = hamilton(qb, exp_of(r.r));
  const Vec3 difference = sub_quat(qa, qb);
  REQUIRE_WITHIN("max |sub_quat(qb exp(r), qb) - r|", max_abs_diff(difference, r.r), kDifferenceTol,
                 [&] { return "sub_quat = " + vector_token(difference); });
}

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

TRANSFORMS_PROPERTY(MulQuatAxis, MatchesProductWithPureQuaternion,
                    (const Quaternion& q, const Vec3& v)) {
  // Exact: the same Hamilton product, with a zero scalar part.
  const Quaternion got = mul_quat_axis(q, v);
  const Quaternion expected = quat_multiply(q, Quaternion{0.0, v.x, v.y, v.z});
  REQUIRE_WITHIN("max |mul_quat_axis(q, v) - q (0, v)|", max_abs_diff(got, expected), kExact,
                 [&] { return "mul_quat_axis = " + quaternion_token(got); });
}

}  // namespace
}  // namespace transforms::properties
