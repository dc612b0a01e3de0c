// Laws of the exponential-map unit (lie.h): exp and log invert each other,
// log ignores the sign of q, slerp hits its end points and turns at constant
// angular speed, the angular distance ignores signs and a common rotation.
#include "harness/property.h"

#include <cmath>
#include <limits>
#include <string>

#include "generators/all.h"
#include "transforms/lie.h"
#include "transforms/quaternion.h"

namespace transforms::properties {
namespace {

/// log(exp(r)) against r, relative to |r|: exp is cos, sin (1 ulp each) and
/// sin(|r|/2)/|r| times r (~2 eps); log is a norm (~1 eps), atan2 (1 ulp) and
/// angle/|u| times u (~2 eps). Near pi, w = cos(|r|/2) is tiny and only
/// absolutely accurate, which moves the angle by ~2 eps: still ~eps of |r|.
constexpr double kLogExpTol = 6 * kEps;

/// exp(log(q)) against q up to sign, component-wise: log ~3 eps relative, exp
/// ~2 eps, and |q| - 1 ~ 1 eps passes through.
constexpr double kExpLogTol = 6 * kEps;

/// slerp(a, b, 0) against a and slerp(a, b, 1) against b up to sign: a* b is
/// ~2 eps off, log and exp of it ~4 eps, the final product ~2 eps.
constexpr double kSlerpEndTol = 8 * kEps;

/// Angular distances in radians, absolute: each slerp result is ~4 eps off
/// component-wise, which moves the angle between two of them by up to
/// 2 * 2 * 4 eps; the product |s - t| angle(a, b) adds ~1 eps of pi.
constexpr double kAngleTol = 16 * kEps;

/// d(c a, c b) against d(a, b), radians: each product is ~1.5 eps off,
/// (c a)* (c b) another ~1.5 eps, and the angle 2 atan2(..) doubles it.
constexpr double kInvarianceTol = 10 * kEps;

/// | |exp(r)| - 1 | for any finite r: cos and sin of the half angle within an
/// ulp each, the ratio sin(half) / half and its product with r ~2 eps; their
/// squares sum to 1 within ~4 eps.
constexpr double kExpNormTol = 4 * kEps;

/// |u x r / |r|| for the vector part u of exp(r), absolute (|u| <= 1): u is
/// sin(half) / half times r / 2, each component ~2 eps off along r, and our
/// r / |r| ~2 eps; the cross product of the two adds ~2 eps.
constexpr double kExpAxisTol = 8 * kEps;

// ---- exp and log ------------------------------------------------------------------

// ---- the whole double range (issue 15): quat_exp takes "any finite r" ----------------

// quat_exp's doc: any finite r, subnormal to DBL_MAX components; unit to
// rounding (it was NaN for {1e155, 0, 0} before issue 15).
// checks: lie.exp_full_range
TRANSFORMS_PROPERTY(QuatExp, UnitForAnyFiniteVector, (const FullRangeVec3& r)) {
  const Quaternion q = quat_exp(r.v);
  REQUIRE_WITHIN("| |exp(r)| - 1 |", std::fabs(safe_length(q) - 1.0), kExpNormTol,
                 [&] { return "exp(r) = " + quaternion_token(q); });
}

// quat_exp's doc: [cos(|r|/2), sin(|r|/2) r/|r|]: the vector part is along r
// at every magnitude. Cannot check the angle itself above ~1e16 (one ulp of
// |r| is more than a turn there; the sign of sin(|r|/2) is not checked).
// checks: lie.exp
TRANSFORMS_PROPERTY(QuatExp, TurnsAboutTheDirectionOfAnyFiniteVector, (const FullRangeVec3& r)) {
  if (r.v == Vec3{0.0, 0.0, 0.0}) return;  // no direction (UnitForAnyFiniteVector covers it)
  const Quaternion q = quat_exp(r.v);
  const Vec3 u = q.vec();
  const Vec3 d = unit(r.v);
  const Vec3 off_axis{u.y * d.z - u.z * d.y, u.z * d.x - u.x * d.z, u.x * d.y - u.y * d.x};
  REQUIRE_WITHIN("|vec(exp(r)) x r / |r||", safe_length(off_axis), kExpAxisTol, [&] {
    return "exp(r) = " + quaternion_token(q) + "\nr / |r| = " + vector_token(d);
  });
}

// quat_log's doc: accurate for tiny rotations too, a vector part of 1e-300 is
// not rounded to zero (it returned 0 below |u| ~ 2e-162 before issue 15).
// checks: lie.log_tiny
TRANSFORMS_PROPERTY(QuatLog, InvertsExpForTinyRotations, (const TinyRotationVector& r)) {
  const Quaternion q = quat_exp(r.r);
  require_unit("exp(r)", q);
  const Vec3 back = quat_log(q);
  REQUIRE_WITHIN(
      "max |log(exp(r)) - r|", max_abs_diff(back, r.r),
      kLogExpTol * safe_length(r.r) + kSubnormalSteps,
      [&] { return "exp(r) = " + quaternion_token(q) + "\nlog(exp(r)) = " + vector_token(back); });
}

// The round trip at any magnitude: exp(log(exp(r))) is exp(r) as a rotation,
// for r up to 1e300 (where log(exp(r)) is r wrapped to the shorter arc) and
// down to subnormal. Cannot catch log taking the long way round (exp of it is
// the same rotation).
TRANSFORMS_PROPERTY(QuatLog, RoundTripsExpOfAnyFiniteVector, (const FullRangeVec3& r)) {
  const Quaternion q = quat_exp(r.v);
  require_unit("exp(r)", q);
  const Vec3 back = quat_log(q);
  const Quaternion again = quat_exp(back);
  REQUIRE_WITHIN("max |exp(log(exp(r))) -+ exp(r)|", rotation_diff(again, q), kExpLogTol, [&] {
    return "exp(r) = " + quaternion_token(q) + "\nlog(exp(r)) = " + vector_token(back) +
           "\nexp(log(exp(r))) = " + quaternion_token(again);
  });
}

// Cannot catch log and exp wrong consistently.
// checks: lie.log_inverts_exp
TRANSFORMS_PROPERTY(QuatExp, LogInvertsExp, (const RotationVector& r)) {
  const Quaternion q = quat_exp(r.r);
  require_unit("exp(r)", q);
  const Vec3 back = quat_log(q);
  REQUIRE_WITHIN("max |log(exp(r)) - r|", max_abs_diff(back, r.r), kLogExpTol * length(r.r), [&] {
    return "exp(r) = " + quaternion_token(q) + "\nlog(exp(r)) = " + vector_token(back);
  });
}

// Cannot catch the long way round (exp of it is q again; next law).
TRANSFORMS_PROPERTY(QuatLog, ExpInvertsLog, (const Quaternion& q)) {
  const Vec3 r = quat_log(q);
  const Quaternion back = quat_exp(r);
  REQUIRE_WITHIN("max |exp(log(q)) -+ q|", rotation_diff(back, q), kExpLogTol, [&] {
    return "log(q) = " + vector_token(r) + "\nexp(log(q)) = " + quaternion_token(back);
  });
}

// checks: lie.log_range_sign
TRANSFORMS_PROPERTY(QuatLog, SameForAntipodes, (const Quaternion& q)) {
  // Exact: log takes the w >= 0 form of q, so q and -q give the same bits;
  // at exactly half a turn (w == 0) either axis sign is the same rotation,
  // and the documented choice follows q's vector part.
  const Vec3 of_q = quat_log(q);
  const Vec3 of_minus_q = quat_log(quat_negate(q));
  const bool same = of_minus_q == of_q || (q.w == 0.0 && of_minus_q == -of_q);
  require(same, [&] {
    return "log(q) = " + vector_token(of_q) + " but log(-q) = " + vector_token(of_minus_q);
  });
}

// ---- slerp ----------------------------------------------------------------------------

// Cannot catch a wrong path between the ends (next law).
// checks: lie.slerp
TRANSFORMS_PROPERTY(Slerp, HitsEndpoints, (const RotationPair& p)) {
  const Quaternion start = slerp(p.a, p.b, 0.0);
  const Quaternion end = slerp(p.a, p.b, 1.0);
  REQUIRE_WITHIN("max |slerp(a, b, 0) - a|", max_abs_diff(start, p.a), kSlerpEndTol,
                 [&] { return "slerp(a, b, 0) = " + quaternion_token(start); });
  REQUIRE_WITHIN("max |slerp(a, b, 1) -+ b|", rotation_diff(end, p.b), kSlerpEndTol,
                 [&] { return "slerp(a, b, 1) = " + quaternion_token(end); });
}

// Cannot catch a constant-speed walk along the wrong great circle of the same length.
// checks: lie.slerp
TRANSFORMS_PROPERTY(Slerp, TurnsAtConstantSpeed,
                    (const RotationPair& p, const Fraction& s, const Fraction& t)) {
  // The angle walked between parameters s and t is |s - t| times the whole
  // angle from a to b (along the shorter arc, which is at most pi).
  const Quaternion at_s = slerp(p.a, p.b, s.t);
  const Quaternion at_t = slerp(p.a, p.b, t.t);
  require_unit("slerp(a, b, s)", at_s);
  require_unit("slerp(a, b, t)", at_t);
  const double walked = angular_distance(at_s, at_t);
  const double expected = std::fabs(s.t - t.t) * angular_distance(p.a, p.b);
  REQUIRE_WITHIN("|angle(slerp(s), slerp(t)) - |s - t| angle(a, b)|", std::fabs(walked - expected),
                 kAngleTol, [&] {
                   return "angle walked " + number_token(walked) + " rad, expected " +
                          number_token(expected) + " rad";
                 });
}

// ---- angular distance ----------------------------------------------------------------

// checks: lie.angular_distance
TRANSFORMS_PROPERTY(AngularDistance, SameForAntipodes, (const RotationPair& p)) {
  // Exact: a* (-b) is -(a* b) bit for bit, and the distance uses |w| and |u|.
  const double d = angular_distance(p.a, p.b);
  const double d_minus = angular_distance(p.a, quat_negate(p.b));
  require(d == d_minus, [&] {
    return "d(a, b) = " + number_token(d) + " but d(a, -b) = " + number_token(d_minus);
  });
}

// Cannot catch a distance that is invariant but wrongly scaled.
TRANSFORMS_PROPERTY(AngularDistance, InvariantUnderCommonRotation,
                    (const RotationPair& p, const Quaternion& c)) {
  const Quaternion ca = quat_multiply(c, p.a);
  const Quaternion cb = quat_multiply(c, p.b);
  require_unit("c a", ca);
  require_unit("c b", cb);
  const double before = angular_distance(p.a, p.b);
  const double after = angular_distance(ca, cb);
  REQUIRE_WITHIN("|d(c a, c b) - d(a, b)|", std::fabs(after - before), kInvarianceTol, [&] {
    return "d(a, b) = " + number_token(before) + ", d(c a, c b) = " + number_token(after);
  });
}

}  // namespace
}  // namespace transforms::properties
