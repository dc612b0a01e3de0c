#include "transforms/kinematics.h"

#include <cmath>

#include "expect.h"

namespace transforms {
namespace {

// checks: kin.mul_quat_axis
TEST(MulQuatAxisTest, IsProductWithPureQuaternion) {
  const Quaternion q = normalize(Quaternion{0.3, -0.1, 0.8, 0.2});
  const Vec3 axis{0.5, -2, 1};
  EXPECT_EQ(mul_quat_axis(q, axis), quat_multiply(q, Quaternion{0, axis.x, axis.y, axis.z}));
}

TEST(QuatToVelTest, QuarterTurnAboutYOverHalfSecond) {
  const Quaternion q = axis_angle_to_quat(Vec3{0, 1, 0}, pi / 2);
  expect_near(quat_to_vel(q, 0.5), Vec3{0, pi, 0}, 4 * kUnitTol);
}

// checks: kin.vel_identity_zero
TEST(QuatToVelTest, IdentityIsZero) {
  EXPECT_EQ(quat_to_vel(Quaternion::identity(), 0.01), (Vec3{0, 0, 0}));
}

// checks: kin.vel_short_way
TEST(QuatToVelTest, PastPiGoesTheShortWay) {
  // 270 degrees about +z is -90 degrees about +z.
  const Quaternion q = axis_angle_to_quat(Vec3{0, 0, 1}, 1.5 * pi);
  expect_near(quat_to_vel(q, 1.0), Vec3{0, 0, -pi / 2}, 4 * kUnitTol);
}

// checks: kin.sub_quat
TEST(SubQuatTest, InvertsIntegration) {
  const Quaternion qb = normalize(Quaternion{0.9, 0.1, -0.3, 0.2});
  const Vec3 r{0.2, -0.4, 0.1};
  const Quaternion qa = quat_integrate(qb, r, 1.0);  // qb * exp(r)
  expect_near(sub_quat(qa, qb), r, 4 * kUnitTol);
}

// checks: kin.deriv_quat
TEST(DerivQuatTest, IsHalfProduct) {
  const Quaternion q{0, 0, 0, 1};
  // 1/2 k (0, 2, 0, 0) = 1/2 (2 k i) = j.
  EXPECT_EQ(deriv_quat(q, Vec3{2, 0, 0}), (Quaternion{0, 0, 1, 0}));
}

// checks: kin.integrate_zero_vel
TEST(QuatIntegrateTest, ZeroVelocityNormalizesOnly) {
  EXPECT_EQ(quat_integrate(Quaternion{2, 0, 0, 0}, Vec3{0, 0, 0}, 1.0), Quaternion::identity());
}

// checks: kin.integrate
TEST(QuatIntegrateTest, BodyFrameVelocity) {
  // Yaw 90 degrees, then spin about the body's x axis (world y) by 90 degrees.
  const Quaternion q = yaw_quaternion(pi / 2);
  const Quaternion out = quat_integrate(q, Vec3{pi, 0, 0}, 0.5);
  expect_near(out, quat_multiply(q, axis_angle_to_quat(Vec3{1, 0, 0}, pi / 2)), kUnitTol);
}

// A q far beyond unit in any one component (the others 0) is normalized
// before the product, as q = unit would be: finite, and bit for bit the
// unit q's answer. (A guard reading one component only would let three of
// these overflow.)
// checks: kin.integrate_normalizes
TEST(QuatIntegrateTest, HugeInAnyComponentIsNormalizedFirst) {
  const Vec3 vel{0.3, -0.2, 0.5};
  for (int k = 0; k < 4; ++k) {
    double c[4] = {0.0, 0.0, 0.0, 0.0};
    c[k] = 1.7e308;
    const Quaternion huge{c[0], c[1], c[2], c[3]};
    const Quaternion got = quat_integrate(huge, vel, 1.5);
    EXPECT_EQ(got, quat_integrate(normalize(huge), vel, 1.5)) << "component " << k;
    for (const double x : {got.w, got.x, got.y, got.z}) EXPECT_TRUE(std::isfinite(x)) << k;
  }
}

// A tiny angular velocity with three distinct components, for a time that
// makes the angle ordinary: the turn is about its own direction (1, -2, 2)/3
// by |vel| scale, the rescaled velocity's, in every component.
constexpr double kTinyTurnTol = 8 * kUnitTol;
// checks: kin.integrate_axis_any_length, kin.vel_tiny_axis
TEST(QuatIntegrateTest, TinySpeedTurnsAboutItsOwnDirection) {
  const Vec3 axis{1.0 / 3.0, -2.0 / 3.0, 2.0 / 3.0};
  for (const double tiny : {1e-20, 1e-200, 1e-300}) {
    const Vec3 vel{tiny, -2.0 * tiny, 2.0 * tiny};  // |vel| = 3 tiny
    const double scale = 0.9 / (3.0 * tiny);
    expect_near(quat_integrate(Quaternion::identity(), vel, scale), axis_angle_to_quat(axis, 0.9),
                kTinyTurnTol);
    // And back: a turn of 3 tiny about the axis has that velocity over dt = 1.
    const Vec3 back = quat_to_vel(quat_exp(vel), 1.0);
    EXPECT_NEAR(back.x / tiny, 1.0, kTinyTurnTol) << tiny;
    EXPECT_NEAR(back.y / tiny, -2.0, 2 * kTinyTurnTol) << tiny;
    EXPECT_NEAR(back.z / tiny, 2.0, 2 * kTinyTurnTol) << tiny;
  }
}

}  // namespace
}  // namespace transforms
