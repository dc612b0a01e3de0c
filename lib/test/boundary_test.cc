// The documented boundaries, on both sides: kMinNorm ("below kMinNorm" is
// rejected or replaced, kMinNorm itself is not), kUnitNormTolerance (on the
// norm, not the squared norm), and the rescaled paths of the norms beyond
// 2^500 (norm.h), each against its exact answer. A `<` turned `<=` at a
// boundary, or the squared norm used for the tolerance, changes one side.
// Last, the thresholds at the values their documentation and error messages
// state, which the tests above cannot see: they name the constants.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "expect.h"
#include "transforms/transforms.h"

namespace transforms {
namespace {

// checks: quat.normalize_tiny_identity
TEST(KMinNormBoundaryTest, NormalizeKeepsTheDirectionAtKMinNormItself) {
  // A single nonzero component: its norm is exactly |component|.
  ASSERT_EQ(quat_norm(Quaternion{0.0, kMinNorm, 0.0, 0.0}), kMinNorm);
  EXPECT_EQ(normalize(Quaternion{0.0, kMinNorm, 0.0, 0.0}), (Quaternion{0.0, 1.0, 0.0, 0.0}));
  EXPECT_EQ(normalize(Quaternion{0.0, 0.5 * kMinNorm, 0.0, 0.0}), Quaternion::identity());
  EXPECT_EQ(normalize3(Vec3{0.0, kMinNorm, 0.0}), (Vec3{0.0, 1.0, 0.0}));
  EXPECT_EQ(normalize3(Vec3{0.0, 0.5 * kMinNorm, 0.0}), (Vec3{1.0, 0.0, 0.0}));
}

// checks: tol.min_norm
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
// checks: quat.is_unit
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
// checks: quat.norm_full_range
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

// The values the headers' prose and the checked functions' messages state:
// tolerances.h "1e-9 admits both", quat_mean_checked's "| |q| - 1 | > 1e-9";
// average.h and nearest_rotation.h "~eps / gap = 2e-8" (a gap of 1e-8), both
// messages "1e-8". Each is probed at half and at one and a half times it, so
// the constant, changed in its header, cannot take the tests that name it
// along (g-tolerances-h-16, g-average-h-32, g-nearest-rotation-h-36 survived
// that way).
constexpr double kStatedUnitNormTolerance = 1e-9;
constexpr double kStatedMinGap = 1e-8;

// checks: tol.unit_norm
TEST(StatedThresholdTest, IsUnitAtTheStatedTolerance) {
  EXPECT_TRUE(is_unit(Quaternion{1.0 + 0.5 * kStatedUnitNormTolerance, 0.0, 0.0, 0.0}));
  EXPECT_FALSE(is_unit(Quaternion{1.0 + 1.5 * kStatedUnitNormTolerance, 0.0, 0.0, 0.0}));
  EXPECT_FALSE(is_unit(Quaternion{0.0, 0.0, 1.0 - 1.5 * kStatedUnitNormTolerance, 0.0}));
}

// `at_gap(g)`, a checked solve of an input whose relative gap is g and whose
// answer is the identity: that answer at 1.5 times the stated gap, kNotUnique
// at half of it.
template <class AtGap>
void expect_unique_down_to_the_stated_gap(AtGap at_gap) {
  const auto above = at_gap(1.5 * kStatedMinGap);
  ASSERT_TRUE(above) << above.error().message;
  EXPECT_EQ(above.value(), Quaternion::identity());
  const auto below = at_gap(0.5 * kStatedMinGap);
  ASSERT_FALSE(below);
  EXPECT_EQ(below.error().code, ErrorCode::kNotUnique);
}

// The identity and a half turn about x, weighted 1 + g and 1 - g: sum w q q^T
// is diag(1 + g, 1 - g, 0, 0), whose two largest eigenvalues are 2 g apart
// over a total weight of 2: a relative gap of g, to rounding (~1e-16).
// checks: mean_checked.not_unique_gap
TEST(StatedThresholdTest, QuatMeanIsUniqueDownToTheStatedGap) {
  const std::array<Quaternion, 2> rotations{Quaternion::identity(), Quaternion{0.0, 1.0, 0.0, 0.0}};
  expect_unique_down_to_the_stated_gap([&rotations](double gap) {
    const std::array<double, 2> weights{1.0 + gap, 1.0 - gap};
    return quat_mean_checked(rotations, weights);
  });
}

// diag(1, g, 0): singular values 1, g, 0, so s2 + s3 = g over |M|_F =
// sqrt(1 + g^2) = 1 to rounding: a relative gap of g. Its nearest rotation is
// the identity (the polar factor keeps the diagonal's signs).
// checks: nearest.checked_gap
TEST(StatedThresholdTest, NearestRotationIsUniqueDownToTheStatedGap) {
  expect_unique_down_to_the_stated_gap([](double gap) {
    return nearest_rotation_checked(Mat3{{1.0, 0.0, 0.0, 0.0, gap, 0.0, 0.0, 0.0, 0.0}});
  });
}

}  // namespace
}  // namespace transforms
