// Laws of SE(3) (se3.h, Frame::between): exp and log invert each other,
// commuting twists add under exp, interpolation hits its end points and moves
// at constant speed along the screw, and between is what compose undoes.
#include "harness/property.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "generators/all.h"
#include "transforms/frame.h"
#include "transforms/se3.h"

namespace transforms::properties {
namespace {

/// log(exp(xi)) against xi. The rotation part as quat_log(quat_exp) (~6 eps
/// of |omega|). The translation part goes through V and V^-1, a handful of
/// cross products and sums each rounding ~eps of |upsilon| |omega|^k; near pi
/// V^-1 amplifies the rotation's own error by |omega| |upsilon| / 2. Relative
/// to |upsilon| + |omega| |upsilon| that is within 64 eps.
constexpr double kLogExpTol = 64 * kEps;

/// exp(log(X)) against X, and compose/between round trips: quaternion parts
/// up to sign within 16 eps, translations within 64 eps of the frames' size.
constexpr double kRotationTol = 16 * kEps;
constexpr double kFrameTol = 64 * kEps;

/// Interpolants: each is a between, a log, an exp and a compose (~4 of the
/// above); a pair of them ~8. Near a half turn between the end frames the log
/// is conditioned like 1 / (pi - angle) in its axis; the generated frames
/// rarely come within 1e-6 of that, and the law allows it explicitly.
constexpr double kInterpolateTol = 512 * kEps;

double size_of(const Frame& f) { return 1.0 + length(f.translation()); }

double frame_diff(const Frame& a, const Frame& b) {
  return std::max(rotation_diff(a.rotation(), b.rotation()),
                  max_abs_diff(a.translation(), b.translation()));
}

/// 1 / (pi - angle of the rotation from a to b), at most 1e6: the
/// conditioning of log near a half turn.
double half_turn_conditioning(const Frame& a, const Frame& b) {
  const Quaternion d = reference::hamilton(conjugated(a.rotation()), b.rotation());
  const double angle = 2.0 * std::atan2(length(d.vec()), std::fabs(d.w));
  return std::min(1e6, 1.0 / std::max(kPi - angle, 1e-6));
}

// Cannot catch exp and log wrong consistently (V and V^-1 both wrong the same way).
// checks: se3.log_inverts_exp
TRANSFORMS_PROPERTY(FrameLog, InvertsExp, (const TwistInput& t)) {
  const Frame x = frame_exp(t.xi);
  require_unit("exp(xi).rotation", x.rotation());
  const Twist back = frame_log(x);
  const double w = length(t.xi.rotation), u = length(t.xi.translation);
  REQUIRE_WITHIN("max |log(exp(xi)).rotation - omega|", max_abs_diff(back.rotation, t.xi.rotation),
                 kLogExpTol * w, [&] { return "log(exp(xi)) = " + twist_token(back); });
  REQUIRE_WITHIN("max |log(exp(xi)).translation - upsilon|",
                 max_abs_diff(back.translation, t.xi.translation), kLogExpTol * (u + w * u),
                 [&] { return "log(exp(xi)) = " + twist_token(back); });
}

// Cannot catch a twist convention other than Sophus' that is self-consistent.
// checks: se3.exp_inverts_log
TRANSFORMS_PROPERTY(FrameExp, InvertsLog, (const Frame& x)) {
  const Frame back = frame_exp(frame_log(x));
  REQUIRE_WITHIN("max |exp(log(X)).rotation -+ q|", rotation_diff(back.rotation(), x.rotation()),
                 kRotationTol, [&] { return "exp(log(X)) = " + frame_token(back); });
  REQUIRE_WITHIN("max |exp(log(X)).translation - t|",
                 max_abs_diff(back.translation(), x.translation()), kFrameTol * size_of(x),
                 [&] { return "exp(log(X)) = " + frame_token(back); });
}

// Cannot catch an exp that is wrong only for non-commuting (general) twists.
TRANSFORMS_PROPERTY(FrameExp, AddsCommutingTwists, (const CommutingTwists& c)) {
  const Twist sum{c.first.rotation + c.second.rotation, c.first.translation + c.second.translation};
  const Frame together = frame_exp(sum);
  const Frame apart = frame_exp(c.first).compose(frame_exp(c.second));
  const double size = 1.0 + length(c.first.translation) + length(c.second.translation);
  REQUIRE_WITHIN("max |exp(a + b) - exp(a) exp(b)| / size", frame_diff(together, apart) / size,
                 kFrameTol, [&] {
                   return "exp(a + b) = " + frame_token(together) +
                          "\nexp(a) exp(b) = " + frame_token(apart);
                 });
}

// Cannot catch a wrong path between the ends (next law).
// checks: se3.interpolate
TRANSFORMS_PROPERTY(Interpolate, HitsEndpoints, (const Frame& a, const Frame& b)) {
  // At t = 0 the twist is zero and exp of it the identity: exactly a.
  const Frame start = interpolate(a, b, 0.0);
  require(start == a, [&] { return "interpolate(a, b, 0) = " + frame_token(start); });
  const Frame end = interpolate(a, b, 1.0);
  const double tol = kInterpolateTol * (size_of(a) + size_of(b)) * half_turn_conditioning(a, b);
  REQUIRE_WITHIN("max |interpolate(a, b, 1) - b|", frame_diff(end, b), tol,
                 [&] { return "interpolate(a, b, 1) = " + frame_token(end); });
}

// Cannot catch a constant-speed motion along another screw with the same end points.
// checks: se3.interpolate
TRANSFORMS_PROPERTY(Interpolate, MovesAtConstantSpeed,
                    (const Frame& a, const Frame& b, const Fraction& s, const Fraction& t)) {
  // The motion from the interpolant at s to the one at t is (t - s) times
  // the whole twist, wherever s is: constant body velocity along the screw.
  const Twist whole = frame_log(a.between(b));
  const Frame step = interpolate(a, b, s.t).between(interpolate(a, b, t.t));
  const double k = t.t - s.t;
  const Frame expected = frame_exp(Twist{k * whole.rotation, k * whole.translation});
  const double tol = kInterpolateTol * (size_of(a) + size_of(b)) * half_turn_conditioning(a, b);
  REQUIRE_WITHIN(
      "max |between(X(s), X(t)) - exp((t - s) xi)|", frame_diff(step, expected), tol, [&] {
        return "between = " + frame_token(step) + "\nexp((t - s) xi) = " + frame_token(expected);
      });
}

// Cannot catch between and compose wrong consistently (the unit test checks inverse().compose).
// checks: frame.between
TRANSFORMS_PROPERTY(FrameBetween, ComposeUndoesIt,
                    (const Frame& world_from_a, const Frame& world_from_b)) {
  const Frame a_from_b = world_from_a.between(world_from_b);
  const Frame back = world_from_a.compose(a_from_b);
  const double tol = kFrameTol * (size_of(world_from_a) + size_of(world_from_b));
  REQUIRE_WITHIN("max |a.compose(a.between(b)) - b|", frame_diff(back, world_from_b), tol,
                 [&] { return "a.between(b) = " + frame_token(a_from_b); });
}

// --- the whole double range (every component zero, subnormal, or up to 1e300) ---

/// exp's translation against our own decomposition of it, relative to
/// |upsilon|: frame_exp's two cross products with the unit axis and two
/// multiply-adds (~6 eps of |upsilon|), our axial projection and the length
/// of the rest (~6 eps), and the sin(t/2) / (t/2) factor (~2 eps).
constexpr double kAxialTol = 32 * kEps;

/// a - s b in our own arithmetic.
Vec3 minus_scaled(const Vec3& a, double s, const Vec3& b) {
  return Vec3{a.x - s * b.x, a.y - s * b.y, a.z - s * b.z};
}

// frame_exp's doc: any finite twist. V(omega) upsilon keeps upsilon's part
// along the axis n = omega / |omega| and turns its perpendicular part, shrunk
// by sin(t/2) / (t/2), t = |omega|: both checked here without a cross product
// (so without a convention for its sign). Cannot catch a perpendicular part
// turned by the wrong angle (InvertsLog and the scipy oracle do).
// checks: se3.exp_full_range
TRANSFORMS_PROPERTY(FrameExp, KeepsAxialPartAndShrinksTheRestForAnyFiniteTwist,
                    (const FullRangeVec3& omega, const FullRangeVec3& upsilon)) {
  const Frame x = frame_exp(Twist{omega.v, upsilon.v});
  require_unit("exp(xi).rotation", x.rotation());
  const Vec3& u = upsilon.v;
  const Vec3& got = x.translation();
  require(all_finite(got), [&] { return "translation " + vector_token(got) + " is not finite"; });
  const double t = safe_length(omega.v);
  const double size = safe_length(u);
  if (t == 0.0) {
    require(got == u, [&] { return "omega = 0 but translation " + vector_token(got); });
    return;
  }
  const Vec3 n = reference::unit(omega.v);
  const double axial = reference::dot(n, u), got_axial = reference::dot(n, got);
  const double perpendicular = safe_length(minus_scaled(u, axial, n));
  const double got_perpendicular = safe_length(minus_scaled(got, got_axial, n));
  // sin(t/2) / (t/2), 1 to double accuracy below 1e-8.
  const double half = 0.5 * t;
  const double shrink = half < 1e-8 ? 1.0 : std::fabs(std::sin(half)) / half;
  const double tol = kAxialTol * size + kSubnormalSteps;
  REQUIRE_WITHIN("|n . exp(xi).translation - n . upsilon|", std::fabs(got_axial - axial), tol,
                 [&] { return "translation = " + vector_token(got); });
  REQUIRE_WITHIN("|perpendicular part - sin(t/2)/(t/2) |upsilon_perp||",
                 std::fabs(got_perpendicular - shrink * perpendicular), tol,
                 [&] { return "translation = " + vector_token(got); });
}

// frame_log at any distance from the origin: V^-1 is at most pi/2 in size
// (at a half turn), so a translation up to 1e300 has a finite twist that
// exp takes back. Cannot catch log and exp wrong consistently (InvertsExp).
// checks: se3.exp_inverts_log
TRANSFORMS_PROPERTY(FrameLog, InvertedByExpAtAnyDistance,
                    (const Quaternion& q, const FullRangeVec3& p)) {
  const Frame x(q, p.v);
  const Twist xi = frame_log(x);
  require(all_finite(xi.rotation) && all_finite(xi.translation),
          [&] { return "frame_log = " + twist_token(xi) + " is not finite"; });
  const Frame back = frame_exp(xi);
  const double tol = kFrameTol * (1.0 + safe_length(p.v)) + kSubnormalSteps;
  REQUIRE_WITHIN("max |exp(log(X)) - X|", frame_diff(back, x), tol,
                 [&] { return "log = " + twist_token(xi) + "\nexp(log) = " + frame_token(back); });
}

// frame_log's doc: omega is quat_log's, which gives q and -q the same answer;
// so does frame_log, bit for bit, except at exactly a half turn (w = 0), where
// quat_log takes the axis sign from q's vector part. Cannot catch a twist
// wrong for both signs alike (InvertedByExpAtAnyDistance).
// checks: se3.log_sign_insensitive
TRANSFORMS_PROPERTY(FrameLog, SameForQAndMinusQ, (const Quaternion& q, const FullRangeVec3& p)) {
  if (q.w == 0.0) return;
  const Twist a = frame_log(Frame(q, p.v)), b = frame_log(Frame(negated(q), p.v));
  require(a == b, [&] { return "log(q) = " + twist_token(a) + "\nlog(-q) = " + twist_token(b); });
}

// between at any scale of translation: R_a^T (t_b - t_a), its difference
// within 2e300. Cannot catch between and compose wrong consistently (ComposeUndoesIt).
TRANSFORMS_PROPERTY(FrameBetween, ComposeUndoesItAtAnyDistance,
                    (const Quaternion& qa, const FullRangeVec3& ta, const Quaternion& qb,
                     const FullRangeVec3& tb)) {
  const Frame world_from_a(qa, ta.v), world_from_b(qb, tb.v);
  const Frame a_from_b = world_from_a.between(world_from_b);
  require(all_finite(a_from_b.translation()),
          [&] { return "a.between(b) = " + frame_token(a_from_b) + " is not finite"; });
  const Frame back = world_from_a.compose(a_from_b);
  const double tol =
      kFrameTol * (1.0 + safe_length(ta.v) + safe_length(tb.v)) + kSubnormalSteps;
  REQUIRE_WITHIN("max |a.compose(a.between(b)) - b|", frame_diff(back, world_from_b), tol,
                 [&] { return "a.between(b) = " + frame_token(a_from_b); });
}

}  // namespace
}  // namespace transforms::properties
