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
TRANSFORMS_PROPERTY(FrameBetween, ComposeUndoesIt,
                    (const Frame& world_from_a, const Frame& world_from_b)) {
  const Frame a_from_b = world_from_a.between(world_from_b);
  const Frame back = world_from_a.compose(a_from_b);
  const double tol = kFrameTol * (size_of(world_from_a) + size_of(world_from_b));
  REQUIRE_WITHIN("max |a.compose(a.between(b)) - b|", frame_diff(back, world_from_b), tol,
                 [&] { return "a.between(b) = " + frame_token(a_from_b); });
}

}  // namespace
}  // namespace transforms::properties
