#include "transforms/vector.h"

#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "expect.h"

namespace transforms {
namespace {

// checks: vec.cross
TEST(Vec3Test, CrossIsRightHanded) {
  EXPECT_EQ(cross(Vec3{1, 0, 0}, Vec3{0, 1, 0}), (Vec3{0, 0, 1}));
  EXPECT_EQ(cross(Vec3{0, 1, 0}, Vec3{0, 0, 1}), (Vec3{1, 0, 0}));
  EXPECT_EQ(cross(Vec3{0, 0, 1}, Vec3{1, 0, 0}), (Vec3{0, 1, 0}));
}

// Every inline operator, component by component, on distinct components (so a
// component read from its neighbour, or a sign or an operator swapped, shows).
// checks: vec.array_order
TEST(Vec3Test, InlineOperatorsComponentwise) {
  const Vec3 a{1.0, 2.0, 4.0};
  const Vec3 b{8.0, 16.0, 32.0};
  EXPECT_EQ(a + b, (Vec3{9.0, 18.0, 36.0}));
  EXPECT_EQ(b - a, (Vec3{7.0, 14.0, 28.0}));
  EXPECT_EQ(-a, (Vec3{-1.0, -2.0, -4.0}));
  EXPECT_EQ(0.5 * b, (Vec3{4.0, 8.0, 16.0}));
  EXPECT_EQ(b * 0.5, (Vec3{4.0, 8.0, 16.0}));
  EXPECT_EQ(dot(a, b), 8.0 + 32.0 + 128.0);
  EXPECT_EQ(cross(a, b),
            (Vec3{2.0 * 32.0 - 4.0 * 16.0, 4.0 * 8.0 - 1.0 * 32.0, 1.0 * 16.0 - 2.0 * 8.0}));
  EXPECT_EQ(cross(Vec3{1.0, 2.0, 3.0}, Vec3{4.0, 5.0, 7.0}), (Vec3{-1.0, 5.0, -3.0}));
  const std::array<double, 3> xyz{3.0, 5.0, 7.0};
  EXPECT_EQ(Vec3::from_array(xyz), (Vec3{3.0, 5.0, 7.0}));
  EXPECT_EQ((Vec3{3.0, 5.0, 7.0}.to_array()), xyz);
}

// checks: vec.dot, vec.norm_plain_formula
TEST(Vec3Test, DotAndNorm) {
  EXPECT_EQ(dot(Vec3{1, 2, 3}, Vec3{4, -5, 6}), 12.0);
  EXPECT_EQ(norm(Vec3{3, 4, 12}), 13.0);
}

// checks: vec.normalize3_tiny_x
TEST(Normalize3Test, TinyVectorBecomesPlusX) {
  EXPECT_EQ(normalize3(Vec3{1e-16, 0, 0}), (Vec3{1, 0, 0}));
  expect_near(normalize3(Vec3{0, 0, -2}), Vec3{0, 0, -1}, kUnitTol);
}

// checks: vec.normalize3_checked_errors
TEST(Normalize3CheckedTest, RejectsZeroAndNonFinite) {
  auto zero = normalize3_checked(Vec3{0, 0, 0});
  ASSERT_FALSE(zero.ok());
  EXPECT_EQ(zero.error().code, ErrorCode::kZeroNorm);
  auto nan = normalize3_checked(Vec3{std::numeric_limits<double>::quiet_NaN(), 0, 0});
  ASSERT_FALSE(nan.ok());
  EXPECT_EQ(nan.error().code, ErrorCode::kNonFinite);
  EXPECT_NE(nan.error().message.find("non-finite"), std::string::npos);
  EXPECT_THROW(static_cast<void>(nan.value()), BadResultAccess);
  expect_near(normalize3_checked(Vec3{0, 3, 4}).value(), Vec3{0, 0.6, 0.8}, kUnitTol);
}

// checks: mat3.row_major, mat3.column_row
TEST(Mat3Test, RowMajorLayout) {
  const double rows[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  const Mat3 m = Mat3::from_row_major(rows);
  EXPECT_EQ(m(0, 2), 3.0);
  EXPECT_EQ(m(2, 0), 7.0);
  EXPECT_EQ(m.column(1), (Vec3{2, 5, 8}));
  EXPECT_EQ(transpose(m)(0, 2), 7.0);
  EXPECT_EQ(determinant(m), 0.0);
  EXPECT_EQ(determinant(Mat3::identity()), 1.0);
}

// checks: mat3.product
TEST(Mat3Test, ProductOrder) {
  const double a_rows[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};  // yaw +90 degrees
  const double b_rows[9] = {1, 0, 0, 0, 0, -1, 0, 1, 0};  // roll +90 degrees
  const Mat3 ab = Mat3::from_row_major(a_rows) * Mat3::from_row_major(b_rows);
  // Columns of a*b are a applied to b's columns: b sends z to -y, a sends -y to +x.
  EXPECT_EQ(ab.column(2), (Vec3{1, 0, 0}));
}

}  // namespace
}  // namespace transforms

namespace transforms {
namespace {

// checks: vec.normalize3_full_range
TEST(Normalize3Test, HugeFiniteDoesNotOverflowToZero) {
  testing::expect_near(normalize3(Vec3{0, 1e200, 0}), Vec3{0, 1, 0}, 0.0);
  testing::expect_near(normalize3_checked(Vec3{3e300, 4e300, 0}).value(), Vec3{0.6, 0.8, 0},
                       testing::kUnitTol);
}

// In [2^-500, 2^500] the norm is the plain sqrt(x^2 + y^2 + z^2), evaluated
// as mju_norm3 does, bit for bit: 3000 seeded vectors across that range.
// checks: vec.norm_plain_formula
TEST(NormTest, PlainFormulaBitForBitInsideItsRange) {
  std::mt19937_64 rng(2026);
  for (int n = 0; n < 3000; ++n) {
    const int e = static_cast<int>(rng() % 990) - 495;  // keeps |v| inside [2^-500, 2^500]
    const Vec3 v{std::ldexp(uniform_unit_interval(rng) + 0.5, e),
                 std::ldexp(uniform_unit_interval(rng) - 0.5, e),
                 std::ldexp(uniform_unit_interval(rng) * 0.75, e)};
    EXPECT_EQ(norm(v), std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z)) << "2^" << e;
  }
}

}  // namespace
}  // namespace transforms
