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

}  // namespace
}  // namespace transforms
