#include "transforms/quaternion.h"

#include <cmath>
#include <limits>

#include "expect.h"

namespace transforms {
namespace {

constexpr Quaternion kI{0, 1, 0, 0};
constexpr Quaternion kJ{0, 0, 1, 0};
constexpr Quaternion kK{0, 0, 0, 1};

// checks: quat.multiply_b_first
TEST(QuatMultiplyTest, HamiltonUnits) {
  // i j = k, j k = i, k i = j, and i^2 = j^2 = k^2 = ijk = -1.
  EXPECT_EQ(quat_multiply(kI, kJ), kK);
  EXPECT_EQ(quat_multiply(kJ, kK), kI);
  EXPECT_EQ(quat_multiply(kK, kI), kJ);
  EXPECT_EQ(quat_multiply(kJ, kI), quat_negate(kK));
  EXPECT_EQ(quat_multiply(kI, kI), (Quaternion{-1, 0, 0, 0}));
  EXPECT_EQ(quat_multiply(quat_multiply(kI, kJ), kK), (Quaternion{-1, 0, 0, 0}));
}

TEST(QuatMultiplyTest, IdentityIsNeutral) {
  const Quaternion q{0.5, -0.5, 0.5, 0.5};
  EXPECT_EQ(quat_multiply(Quaternion::identity(), q), q);
  EXPECT_EQ(quat_multiply(q, Quaternion::identity()), q);
}

// checks: quat.conjugate
TEST(QuatConjugateTest, InvertsUnitQuaternion) {
  const Quaternion q{0.5, -0.5, 0.5, 0.5};
  EXPECT_EQ(quat_conjugate(q), (Quaternion{0.5, 0.5, -0.5, -0.5}));
  expect_near(quat_multiply(q, quat_conjugate(q)), Quaternion::identity(), kUnitTol);
}

// checks: quat.negate
TEST(QuatNegateTest, NegatesAllFour) {
  EXPECT_EQ(quat_negate(Quaternion{1, -2, 3, -4}), (Quaternion{-1, 2, -3, 4}));
}

// checks: quat.from_wxyz, quat.from_xyzw, quat.to_wxyz, quat.to_xyzw
TEST(QuaternionOrderTest, WxyzAndXyzwCrossings) {
  const double wxyz[4] = {0.1, 0.2, 0.3, 0.4};
  const double xyzw[4] = {0.2, 0.3, 0.4, 0.1};
  EXPECT_EQ(from_wxyz(wxyz), from_xyzw(xyzw));
  EXPECT_EQ(from_wxyz(wxyz).w, 0.1);
  EXPECT_EQ(to_xyzw(from_wxyz(wxyz)), (std::array<double, 4>{0.2, 0.3, 0.4, 0.1}));
  EXPECT_EQ(to_wxyz(from_xyzw(xyzw)), (std::array<double, 4>{0.1, 0.2, 0.3, 0.4}));
}

TEST(NormalizeTest, ScalesToUnit) {
  expect_near(normalize(Quaternion{2, 0, 0, 0}), Quaternion::identity(), kUnitTol);
  expect_near(normalize(Quaternion{1, 1, 1, 1}), Quaternion{0.5, 0.5, 0.5, 0.5}, kUnitTol);
  EXPECT_EQ(quat_norm(Quaternion{1, 1, 1, 1}), 2.0);
}

// checks: quat.normalize_tiny_identity
TEST(NormalizeTest, TinyBecomesIdentity) {
  EXPECT_EQ(normalize(Quaternion{0, 1e-16, 0, 0}), Quaternion::identity());
}

// checks: quat.normalize_checked_errors
TEST(NormalizeCheckedTest, RejectsZero) {
  const auto result = normalize_checked(Quaternion{0, 0, 0, 0});
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().code, ErrorCode::kZeroNorm);
  EXPECT_NE(result.error().message.find("too small"), std::string::npos) << result.error().message;
}

// checks: quat.normalize_checked_errors
TEST(NormalizeCheckedTest, RejectsNonFinite) {
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    const auto result = normalize_checked(Quaternion{1, 0, bad, 0});
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.error().code, ErrorCode::kNonFinite);
  }
}

// checks: quat.normalize_checked_no_nan
TEST(NormalizeCheckedTest, AcceptsOrdinary) {
  expect_near(normalize_checked(Quaternion{0, 0, 0, -3}).value(), Quaternion{0, 0, 0, -1},
              kUnitTol);
}

// checks: quat.is_unit
TEST(IsUnitTest, Boundaries) {
  EXPECT_TRUE(is_unit(Quaternion::identity()));
  EXPECT_FALSE(is_unit(Quaternion{1.0 + 1e-6, 0, 0, 0}));
  EXPECT_FALSE(is_unit(Quaternion{std::numeric_limits<double>::quiet_NaN(), 0, 0, 0}));
}

// checks: quat.canonical_w_zero
TEST(CanonicalTest, MakesLeadingComponentPositive) {
  EXPECT_EQ(canonical(Quaternion{-0.5, 0.5, -0.5, 0.5}), (Quaternion{0.5, -0.5, 0.5, -0.5}));
  EXPECT_EQ(canonical(Quaternion{0, -1, 0, 0}), (Quaternion{0, 1, 0, 0}));
  EXPECT_EQ(canonical(Quaternion{0.5, 0.5, -0.5, 0.5}), (Quaternion{0.5, 0.5, -0.5, 0.5}));
}

}  // namespace
}  // namespace transforms

namespace transforms {
namespace {

TEST(NormalizeTest, HugeFiniteDoesNotOverflowToZero) {
  // |q|^2 overflows to infinity above ~1.3e154; the quaternion itself is fine.
  testing::expect_near(normalize(Quaternion{1e155, 0, 0, 0}), Quaternion::identity(), 0.0);
  testing::expect_near(normalize(Quaternion{0, 3e200, 0, -4e200}), Quaternion{0, 0.6, 0, -0.8},
                       testing::kUnitTol);
  testing::expect_near(normalize_checked(Quaternion{-1e300, 0, 0, 0}).value(),
                       Quaternion{-1, 0, 0, 0}, 0.0);
}

// checks: quat.default_identity
TEST(QuaternionTest, DefaultConstructedIsTheIdentity) {
  const Quaternion declared;
  EXPECT_EQ(declared, (Quaternion{1.0, 0.0, 0.0, 0.0}));
  EXPECT_EQ(Quaternion{}, Quaternion::identity());
  EXPECT_EQ(rotate_vector(declared, Vec3{0.25, -0.5, 2.0}), (Vec3{0.25, -0.5, 2.0}));
}

}  // namespace
}  // namespace transforms
