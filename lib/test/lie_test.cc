#include "transforms/lie.h"

#include <cmath>

#include "expect.h"

namespace transforms {
namespace {

// checks: lie.exp
TEST(QuatExpTest, MatchesAxisAngle) {
  const Vec3 axis = normalize3(Vec3{1, -2, 2});
  expect_near(quat_exp(0.7 * axis), axis_angle_to_quat(axis, 0.7), kUnitTol);
}

// checks: lie.exp_small
TEST(QuatExpTest, ZeroAndTiny) {
  EXPECT_EQ(quat_exp(Vec3{0, 0, 0}), Quaternion::identity());
  // |r|^2 underflows to zero here; the series keeps the direction.
  const Quaternion q = quat_exp(Vec3{1e-170, 0, 0});
  EXPECT_EQ(q.w, 1.0);
  EXPECT_EQ(q.x, 0.5e-170);
}

// checks: lie.log_inverts_exp
TEST(QuatLogTest, InvertsExp) {
  const Vec3 r{0.3, -1.1, 2.0};
  expect_near(quat_log(quat_exp(r)), r, 8 * kUnitTol);
}

// checks: lie.log_range_sign
TEST(QuatLogTest, AntipodeGivesSameVector) {
  const Quaternion q = quat_exp(Vec3{0.3, -1.1, 2.0});
  expect_near(quat_log(quat_negate(q)), quat_log(q), 8 * kUnitTol);
}

TEST(QuatLogTest, IdentityIsZero) { EXPECT_EQ(quat_log(Quaternion::identity()), (Vec3{0, 0, 0})); }

// checks: lie.slerp
TEST(SlerpTest, EndPointsAndMidpoint) {
  const Quaternion a = Quaternion::identity();
  const Quaternion b = yaw_quaternion(pi / 2);
  expect_near(slerp(a, b, 0.0), a, kUnitTol);
  expect_near(slerp(a, b, 1.0), b, kUnitTol);
  expect_near(slerp(a, b, 0.5), yaw_quaternion(pi / 4), kUnitTol);
}

TEST(SlerpTest, TakesShorterArcAcrossAntipode) {
  const Quaternion a = yaw_quaternion(0.2);
  const Quaternion b = quat_negate(yaw_quaternion(0.6));  // same rotation as yaw 0.6
  expect_near(canonical(slerp(a, b, 0.5)), yaw_quaternion(0.4), kUnitTol);
}

// checks: lie.angular_distance
TEST(AngularDistanceTest, KnownAngles) {
  EXPECT_NEAR(angular_distance(yaw_quaternion(0.1), yaw_quaternion(0.5)), 0.4, 4 * kUnitTol);
  EXPECT_NEAR(angular_distance(yaw_quaternion(0.1), quat_negate(yaw_quaternion(0.1))), 0.0,
              kUnitTol);
  EXPECT_NEAR(angular_distance(Quaternion::identity(), Quaternion{0, 1, 0, 0}), pi, kUnitTol);
  // Near zero, where 2 acos(w) would round to 0 or to ~2e-8.
  EXPECT_NEAR(angular_distance(Quaternion::identity(), yaw_quaternion(1e-12)), 1e-12, 1e-27);
}

// At exactly pi (w = 0) the axis is q's vector part, with its sign: q and -q
// give opposite rotation vectors there (and only there).
// checks: lie.log_at_pi
TEST(QuatLogTest, AtExactlyPiTheAxisIsTheVectorPart) {
  const Quaternion q{0.0, 0.6, -0.8, 0.0};
  expect_near(quat_log(q), Vec3{0.6 * pi, -0.8 * pi, 0.0}, 4 * kUnitTol);
  expect_near(quat_log(quat_negate(q)), Vec3{-0.6 * pi, 0.8 * pi, 0.0}, 4 * kUnitTol);
}

// t outside [0, 1] keeps going at the same speed: t = 2 from identity to a
// turn of 0.5 about z is a turn of 1.0; t = -1 is -0.5.
// checks: lie.slerp_extrapolates
TEST(SlerpTest, OutsideZeroOneExtrapolates) {
  const Quaternion b = yaw_quaternion(0.5);
  expect_near(slerp(Quaternion::identity(), b, 2.0), yaw_quaternion(1.0), 4 * kUnitTol);
  expect_near(slerp(Quaternion::identity(), b, -1.0), yaw_quaternion(-0.5), 4 * kUnitTol);
}

// Half a turn apart: the arc is quat_log(a* b)'s, so halfway from the identity
// to [0, 0, 0, 1] is the quarter turn about +z, and to [0, 0, 0, -1] about -z.
// checks: lie.slerp_half_turn
TEST(SlerpTest, HalfATurnApartTakesQuatLogsArc) {
  expect_near(slerp(Quaternion::identity(), Quaternion{0, 0, 0, 1}, 0.5), yaw_quaternion(0.5 * pi),
              4 * kUnitTol);
  expect_near(slerp(Quaternion::identity(), Quaternion{0, 0, 0, -1}, 0.5),
              yaw_quaternion(-0.5 * pi), 4 * kUnitTol);
}

// Near 0 the distance keeps its digits: 1e-10 rad to ~1e-16 relative (acos
// of the dot product would give 0 or ~1.5e-8).
// checks: lie.angular_distance_small
TEST(AngularDistanceTest, TinyAnglesKeepTheirDigits) {
  for (const double angle : {1e-5, 1e-10, 1e-150}) {
    const double got = angular_distance(Quaternion::identity(), quat_exp(Vec3{0.0, angle, 0.0}));
    EXPECT_NEAR(got / angle, 1.0, 4 * kUnitTol) << angle;
  }
}

}  // namespace
}  // namespace transforms
