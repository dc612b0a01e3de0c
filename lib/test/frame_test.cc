#include "transforms/frame.h"

#include <cmath>
#include <limits>

#include "expect.h"

namespace transforms {
namespace {

// The chapter's scene: the tee turned 0.9 rad about z at (0.12, -0.05, 0), the
// pusher at (0.20, 0.10, 0) in world.
const Frame kWorldFromTee(yaw_quaternion(0.9), Vec3{0.12, -0.05, 0.0});
constexpr Vec3 kPusherWorld{0.20, 0.10, 0.0};

// checks: frame.construct, frame.transform_point
TEST(FrameTest, TransformPointRotatesThenTranslates) {
  const Frame a_from_b(yaw_quaternion(pi / 2), Vec3{1, 0, 0});
  expect_near(a_from_b.transform_point(Vec3{1, 0, 0}), Vec3{1, 1, 0}, kUnitTol);
  expect_near(a_from_b.transform_vector(Vec3{1, 0, 0}), Vec3{0, 1, 0}, kUnitTol);
}

// checks: frame.transform_point
TEST(FrameTest, PusherInTeeFrameMatchesPlanarTrig) {
  // Independent of the quaternion code: undo a planar rotation by hand.
  const double c = std::cos(0.9), s = std::sin(0.9);
  const double dx = kPusherWorld.x - 0.12, dy = kPusherWorld.y + 0.05;
  const Vec3 expected{c * dx + s * dy, -s * dx + c * dy, 0.0};
  expect_near(kWorldFromTee.inverse().transform_point(kPusherWorld), expected, kUnitTol);
  expect_near(kWorldFromTee.inverse_transform_point(kPusherWorld), expected, kUnitTol);
}

// checks: frame.compose
TEST(FrameTest, ComposeCancelsInnerNames) {
  const Frame tee_from_pusher(yaw_quaternion(0.7), Vec3{0.05, 0.02, 0.0});
  const Frame world_from_pusher = kWorldFromTee.compose(tee_from_pusher);
  const Vec3 p_pusher{0.01, -0.03, 0.2};
  expect_near(world_from_pusher.transform_point(p_pusher),
              kWorldFromTee.transform_point(tee_from_pusher.transform_point(p_pusher)), kUnitTol);
}

// checks: frame.inverse
TEST(FrameTest, InverseRotatesTheTranslation) {
  const Frame a_from_b(yaw_quaternion(pi / 2), Vec3{1, 0, 0});
  const Frame b_from_a = a_from_b.inverse();
  // a's origin seen from b: b is turned +90 degrees, so a's origin, one unit
  // along -x of a from b's origin, lies along +y of b... rotated: (0, 1, 0).
  expect_near(b_from_a.translation(), Vec3{0, 1, 0}, kUnitTol);
  const Frame round = a_from_b.compose(b_from_a);
  expect_near(round.rotation(), Quaternion::identity(), kUnitTol);
  expect_near(round.translation(), Vec3{0, 0, 0}, kUnitTol);
}

// checks: frame.make_checked
TEST(FrameMakeCheckedTest, RejectsBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto zero = Frame::make_checked(Quaternion{0, 0, 0, 0}, Vec3{});
  ASSERT_FALSE(zero.ok());
  EXPECT_EQ(zero.error().code, ErrorCode::kZeroNorm);
  auto bad_translation = Frame::make_checked(Quaternion::identity(), Vec3{0, nan, 0});
  ASSERT_FALSE(bad_translation.ok());
  EXPECT_EQ(bad_translation.error().code, ErrorCode::kNonFinite);
  EXPECT_NE(bad_translation.error().message.find("translation"), std::string::npos);
  auto scaled = Frame::make_checked(Quaternion{0, 0, 0, 2}, Vec3{1, 2, 3});
  ASSERT_TRUE(scaled.ok());
  EXPECT_EQ(scaled.value().rotation(), (Quaternion{0, 0, 0, 1}));
}

// checks: frame.normalized
TEST(FrameTest, NormalizedRemovesDrift) {
  Frame f(normalize(Quaternion{1, 1e-3, 0, 0}), Vec3{1, 2, 3});
  for (int i = 0; i < 1000; ++i) f = f.compose(Frame(normalize(Quaternion{1, 1e-3, 0, 0}), Vec3{}));
  EXPECT_NEAR(quat_norm(f.normalized().rotation()), 1.0, kUnitTol);
}

}  // namespace
}  // namespace transforms

namespace transforms {
namespace {

// checks: frame.make_checked
TEST(FrameMakeCheckedTest, HugeRotationIsNormalizedNotZeroed) {
  const auto frame = Frame::make_checked(Quaternion{0, 0, 0, 1e200}, Vec3{1, 2, 3});
  ASSERT_TRUE(frame.ok());
  EXPECT_EQ(frame.value().rotation(), (Quaternion{0, 0, 0, 1}));
}

// checks: frame.rotation_matrix
TEST(FrameTest, RotationMatrixIsQuatToMatrixOfTheRotation) {
  const Quaternion q = normalize(Quaternion{0.3, -0.5, 0.7, 0.2});
  EXPECT_EQ(Frame(q, Vec3{1.0, 2.0, 3.0}).rotation_matrix(), quat_to_matrix(q));
}

}  // namespace
}  // namespace transforms
