#include "transforms/se3.h"

#include <cmath>
#include <limits>

#include "expect.h"

namespace transforms {
namespace {

// exp or log of a unit-scale twist: sin/cos, a cross product or two and a sum,
// each a few ulps of |upsilon| <= ~3.
constexpr double kTwistTol = 16 * kUnitTol;

void expect_frame_near(const Frame& a, const Frame& b, double tol) {
  expect_near(canonical(a.rotation()), canonical(b.rotation()), tol);
  expect_near(a.translation(), b.translation(), tol);
}

// checks: se3.exp
TEST(FrameExpTest, PureTranslationAndPureRotation) {
  const Frame moved = frame_exp(Twist{{0, 0, 0}, {1, -2, 3}});
  EXPECT_EQ(moved.rotation(), Quaternion::identity());
  EXPECT_EQ(moved.translation(), (Vec3{1, -2, 3}));
  const Frame turned = frame_exp(Twist{{0, 0, 0.7}, {0, 0, 0}});
  expect_near(turned.rotation(), yaw_quaternion(0.7), kUnitTol);
  EXPECT_EQ(turned.translation(), (Vec3{0, 0, 0}));
}

// checks: se3.exp
TEST(FrameExpTest, QuarterTurnScrew) {
  // Rotate at pi/2 rad/s about +z while the body moves at (1, 0, 0) in its
  // own (turning) x direction for 1 s: the origin sweeps a quarter circle of
  // radius 2/pi, ending at (2/pi, 2/pi, 0); a speed along z adds a pitch.
  const Frame x = frame_exp(Twist{{0, 0, 0.5 * pi}, {1, 0, 0.25}});
  expect_near(x.rotation(), yaw_quaternion(0.5 * pi), kUnitTol);
  expect_near(x.translation(), (Vec3{2 / pi, 2 / pi, 0.25}), kTwistTol);
}

// For a huge angle t = |omega| the translation V upsilon is upsilon's part
// along the axis plus terms of size |upsilon| / t: C = (t - sin t)/t^3 once
// went to 0 when t^3 overflowed (t > 5.6e102: the translation off by the
// perpendicular part, ~1), and from t ~ 1e154 C times [omega]x^2 upsilon was
// 0 * inf = NaN, which frame_exp_checked returned as ok.
// checks: se3.exp_full_range
TEST(FrameExpTest, HugeRotationVectorKeepsTheAxialPart) {
  const Vec3 axis = normalize3(Vec3{1, 2, 2});
  const Vec3 upsilon{1, 2, 3};
  const Vec3 axial = dot(axis, upsilon) * axis;
  for (const double t : {1e103, 1e154, 1e200, 1e300, std::numeric_limits<double>::max()}) {
    const Twist xi{t * axis, upsilon};
    // The perpendicular terms are below 2 |upsilon| / t < 1e-102.
    expect_near(frame_exp(xi).translation(), axial, kTwistTol);
    const auto checked = frame_exp_checked(xi);
    ASSERT_TRUE(checked) << "t " << t;
    expect_near(checked.value().translation(), axial, kTwistTol);
    expect_near(checked.value().rotation(), quat_exp(t * axis), 0.0);
  }
}

// A rotation vector whose length overflows (a component at DBL_MAX and
// another nonzero: |omega| is inf) still gives a finite frame, the axial part
// of upsilon kept (the fuzz target's seed 1 found NaN for this one).
// checks: se3.exp_full_range
TEST(FrameExpTest, RotationVectorLongerThanDblMaxIsFinite) {
  const double max = std::numeric_limits<double>::max();
  const Twist xi{Vec3{2.7813434007099893e-309, -5.4861240687936887e+303, -max},
                 Vec3{1.0, 2.0, 3.0}};
  const Frame f = frame_exp(xi);
  EXPECT_TRUE(std::isfinite(f.translation().x) && std::isfinite(f.translation().y) &&
              std::isfinite(f.translation().z))
      << f.translation().x << " " << f.translation().y << " " << f.translation().z;
  // The axis is -z but for a y part of 3e-5 (5.5e303 / DBL_MAX): the
  // translation keeps upsilon's axial part, ~3, and shrinks the rest to ~0.
  EXPECT_NEAR(f.translation().z, 3.0, 1e-3);
}

// Half a turn about z with the origin far away: upsilon = V^-1 t is
// (0, -pi/2 p, q) for t = (p, 0, q), below DBL_MAX; |omega|^2 |t| once
// overflowed to inf (and NaN) from |t| ~ 5e307.
// checks: se3.exp_inverts_log
TEST(FrameLogTest, HalfTurnFarFromOrigin) {
  constexpr double p = 5e307, q = 1e307;
  const Twist xi = frame_log(Frame(Quaternion{0, 0, 0, 1}, Vec3{p, 0, q}));
  expect_near(xi.rotation, (Vec3{0, 0, pi}), kUnitTol);
  // A few roundings of |upsilon| ~ 8e307.
  const double tol = kTwistTol * p;
  EXPECT_NEAR(xi.translation.x, 0.0, tol);
  EXPECT_NEAR(xi.translation.y, -0.5 * pi * p, tol);
  EXPECT_NEAR(xi.translation.z, q, tol);
}

bool is_nan(const Frame& f) {
  const Quaternion& q = f.rotation();
  const Vec3& t = f.translation();
  return std::isnan(q.w) && std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z) &&
         std::isnan(t.x) && std::isnan(t.y) && std::isnan(t.z);
}

// The doc: non-finite input gives NaN (and in Debug builds no abort: the
// Frame is the function's own result, not a caller's rotation).
// checks: se3.exp_nan
TEST(FrameExpTest, NonFiniteGivesNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(is_nan(frame_exp(Twist{{0, nan, 0}, {1, 2, 3}})));
  const Frame a(yaw_quaternion(0.2), Vec3{1, 0, 0});
  const Frame b(yaw_quaternion(1.4), Vec3{0, 2, 1});
  EXPECT_TRUE(is_nan(interpolate(a, b, nan)));
}

// checks: se3.exp_small, se3.log_inverts_exp
TEST(FrameLogTest, InvertsExpIncludingTinyAndNearPi) {
  for (const Twist xi : {Twist{{0.3, -1.1, 2.0}, {0.5, 0.2, -1.0}},
                         Twist{{1e-9, 2e-9, 0}, {1, 2, 3}}, Twist{{0, 0, 0}, {1, 2, 3}},
                         Twist{{0, 0, pi - 1e-6}, {1, 2, 3}}, Twist{{2e-5, 0, 0}, {0, 1, 0}}}) {
    const Twist back = frame_log(frame_exp(xi));
    expect_near(back.rotation, xi.rotation, kTwistTol);
    // Near pi, V^-1 is large-ish (|D| -> 1/pi^2) and the quaternion's w is
    // tiny: a few more ulps.
    expect_near(back.translation, xi.translation, 4 * kTwistTol);
  }
}

// checks: frame.between
TEST(FrameBetweenTest, IsInverseCompose) {
  const Frame world_from_a(normalize(Quaternion{0.9, 0.1, -0.3, 0.2}), Vec3{1, 2, 3});
  const Frame world_from_b(normalize(Quaternion{0.1, 0.7, 0.3, -0.2}), Vec3{-2, 0.5, 4});
  const Frame a_from_b = world_from_a.between(world_from_b);
  expect_frame_near(a_from_b, world_from_a.inverse().compose(world_from_b), kTwistTol);
  expect_frame_near(world_from_a.compose(a_from_b), world_from_b, kTwistTol);
}

// checks: se3.interpolate
TEST(InterpolateTest, EndPointsAndMidpoint) {
  const Frame a(yaw_quaternion(0.2), Vec3{1, 0, 0});
  const Frame b(yaw_quaternion(1.4), Vec3{0, 2, 1});
  expect_frame_near(interpolate(a, b, 0.0), a, kTwistTol);
  expect_frame_near(interpolate(a, b, 1.0), b, kTwistTol);
  // Halfway: the same half step twice reaches b.
  const Frame half = interpolate(a, b, 0.5);
  expect_frame_near(half.compose(a.between(half)), b, kTwistTol);
  expect_near(canonical(half.rotation()), yaw_quaternion(0.8), kTwistTol);
}

// checks: se3.exp_checked
TEST(FrameExpCheckedTest, RejectsNonFinite) {
  EXPECT_EQ(frame_exp_checked(Twist{{0, std::numeric_limits<double>::quiet_NaN(), 0}, {0, 0, 0}})
                .error()
                .code,
            ErrorCode::kNonFinite);
  EXPECT_EQ(frame_exp_checked(Twist{{0, 0, 0}, {std::numeric_limits<double>::infinity(), 0, 0}})
                .error()
                .code,
            ErrorCode::kNonFinite);
  EXPECT_TRUE(frame_exp_checked(Twist{{0, 0, 1}, {0, 0, 0}}).ok());
}

// t = 2 and t = -1 keep going along the same screw motion at the same speed.
// checks: se3.interpolate_extrapolates
TEST(InterpolateTest, OutsideZeroOneExtrapolates) {
  const Frame a(yaw_quaternion(0.2), Vec3{1.0, 0.0, 0.5});
  const Frame b(yaw_quaternion(0.6), Vec3{1.5, 0.4, 0.5});
  const Twist step = frame_log(a.between(b));
  for (const double t : {2.0, -1.0}) {
    const Twist scaled{t * step.rotation, t * step.translation};
    expect_frame_near(interpolate(a, b, t), a.compose(frame_exp(scaled)), kTwistTol);
  }
}

// A half turn apart: the rotation halfway is quat_log's arc's (about +z for
// [0, 0, 0, 1]), with the translation moving along with it.
// checks: se3.interpolate_half_turn
TEST(InterpolateTest, HalfATurnApartTakesQuatLogsArc) {
  const Frame b(Quaternion{0.0, 0.0, 0.0, 1.0}, Vec3{0.0, 0.0, 2.0});
  const Frame half = interpolate(Frame::identity(), b, 0.5);
  expect_near(half.rotation(), yaw_quaternion(0.5 * pi), kTwistTol);
  expect_near(half.translation(), Vec3{0.0, 0.0, 1.0}, kTwistTol);
}

// |upsilon| <= (pi/2) |translation|, nearest to equality next to a half turn
// with the translation across the axis; finite for components up to 5e306.
// checks: se3.log_bound
TEST(FrameLogTest, UpsilonIsAtMostHalfPiTimesTheTranslation) {
  for (const double angle : {0.0, 1e-8, 1.0, 3.0, pi - 1e-12, pi}) {
    for (const double t : {1.0, 5e306}) {
      const Frame f(axis_angle_to_quat(Vec3{0.0, 0.0, 1.0}, angle), Vec3{t, 0.0, 0.0});
      const Twist xi = frame_log(f);
      EXPECT_TRUE(std::isfinite(norm(xi.translation))) << angle << " " << t;
      EXPECT_LE(norm(xi.translation), 0.5 * pi * t * (1.0 + 8 * kUnitTol)) << angle << " " << t;
    }
  }
}

}  // namespace
}  // namespace transforms
