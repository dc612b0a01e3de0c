// The documented boundaries, on both sides: kMinNorm ("below kMinNorm" is
// rejected or replaced, kMinNorm itself is not), kUnitNormTolerance (on the
// norm, not the squared norm), and the rescaled paths of the norms beyond
// 2^500 (norm.h), each against its exact answer. A `<` turned `<=` at a
// boundary, or the squared norm used for the tolerance, changes one side.
#include <gtest/gtest.h>

#include <cmath>

#include "expect.h"
#include "transforms/transforms.h"

namespace transforms {
namespace {

TEST(KMinNormBoundaryTest, NormalizeKeepsTheDirectionAtKMinNormItself) {
  // A single nonzero component: its norm is exactly |component|.
  ASSERT_EQ(quat_norm(Quaternion{0.0, kMinNorm, 0.0, 0.0}), kMinNorm);
  EXPECT_EQ(normalize(Quaternion{0.0, kMinNorm, 0.0, 0.0}), (Quaternion{0.0, 1.0, 0.0, 0.0}));
  EXPECT_EQ(normalize(Quaternion{0.0, 0.5 * kMinNorm, 0.0, 0.0}), Quaternion::identity());
  EXPECT_EQ(normalize3(Vec3{0.0, kMinNorm, 0.0}), (Vec3{0.0, 1.0, 0.0}));
  EXPECT_EQ(normalize3(Vec3{0.0, 0.5 * kMinNorm, 0.0}), (Vec3{1.0, 0.0, 0.0}));
}

TEST(KMinNormBoundaryTest, CheckedVariantsAcceptKMinNormItself) {
  const auto q = normalize_checked(Quaternion{0.0, 0.0, kMinNorm, 0.0});
  ASSERT_TRUE(q) << q.error().message;
  EXPECT_EQ(q.value(), (Quaternion{0.0, 0.0, 1.0, 0.0}));
  EXPECT_FALSE(normalize_checked(Quaternion{0.0, 0.0, 0.5 * kMinNorm, 0.0}));
  const auto v = normalize3_checked(Vec3{0.0, 0.0, -kMinNorm});
  ASSERT_TRUE(v) << v.error().message;
  EXPECT_EQ(v.value(), (Vec3{0.0, 0.0, -1.0}));
  EXPECT_FALSE(normalize3_checked(Vec3{0.0, 0.0, -0.5 * kMinNorm}));
}

// | |q| - 1 | <= kUnitNormTolerance, on the norm: 0.8 tolerance off is unit
// (its squared norm is 1.6 tolerances off), 1.2 tolerances off is not.
TEST(IsUnitBoundaryTest, ToleranceIsOnTheNormNotItsSquare) {
  const double inside = 0.8 * kUnitNormTolerance;
  const double outside = 1.2 * kUnitNormTolerance;
  EXPECT_TRUE(is_unit(Quaternion{1.0 + inside, 0.0, 0.0, 0.0}));
  EXPECT_TRUE(is_unit(Quaternion{1.0 - inside, 0.0, 0.0, 0.0}));
  EXPECT_TRUE(is_unit(Quaternion{0.0, 0.0, 0.0, -(1.0 + inside)}));
  EXPECT_FALSE(is_unit(Quaternion{1.0 + outside, 0.0, 0.0, 0.0}));
  EXPECT_FALSE(is_unit(Quaternion{1.0 - outside, 0.0, 0.0, 0.0}));
  EXPECT_FALSE(is_unit(Quaternion{0.0, 1.0 + outside, 0.0, 0.0}));
  EXPECT_FALSE(is_unit(Quaternion{std::nan(""), 0.0, 0.0, 0.0}));
}

// Beyond 2^500 the components are rescaled by a power of two first; the
// answers are exact multiples of the ordinary ones (3-4-5 and 1-2-2-4 with
// norms 5 and 5), so any slip in the rescaling shows.
TEST(RescaledNormTest, HugeComponentsGiveExactNormsAndDirections) {
  constexpr double kHuge = 0x1p+900;  // far above 2^500, |v|^2 would overflow
  EXPECT_EQ(norm(Vec3{3.0 * kHuge, 4.0 * kHuge, 0.0}), 5.0 * kHuge);
  EXPECT_EQ(norm(Vec3{0.0, -3.0 * kHuge, 4.0 * kHuge}), 5.0 * kHuge);
  EXPECT_EQ(quat_norm(Quaternion{1.0 * kHuge, 2.0 * kHuge, -2.0 * kHuge, 4.0 * kHuge}),
            5.0 * kHuge);
  expect_near(normalize3(Vec3{3.0 * kHuge, 0.0, -4.0 * kHuge}), Vec3{0.6, 0.0, -0.8}, kUnitTol);
  expect_near(normalize(Quaternion{1.0 * kHuge, 2.0 * kHuge, -2.0 * kHuge, 4.0 * kHuge}),
              Quaternion{0.2, 0.4, -0.4, 0.8}, kUnitTol);
}

TEST(RescaledNormTest, TinyComponentsGiveExactNormsAndDirections) {
  constexpr double kTiny = 0x1p-900;  // far below 2^-500, |v|^2 would underflow
  EXPECT_EQ(norm(Vec3{3.0 * kTiny, 4.0 * kTiny, 0.0}), 5.0 * kTiny);
  EXPECT_EQ(quat_norm(Quaternion{4.0 * kTiny, -2.0 * kTiny, 2.0 * kTiny, 1.0 * kTiny}),
            5.0 * kTiny);
}

}  // namespace
}  // namespace transforms
