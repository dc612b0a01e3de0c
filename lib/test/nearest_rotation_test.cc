#include "transforms/nearest_rotation.h"

#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "expect.h"

namespace transforms {
namespace {

// Jacobi's eigenvector and a normalization: a few ulps per component.
constexpr double kEigenTol = 8 * kUnitTol;

Mat3 scaled_columns(const Mat3& m, double a, double b, double c) {
  Mat3 r = m;
  for (int row = 0; row < 3; ++row) {
    r(row, 0) *= a;
    r(row, 1) *= b;
    r(row, 2) *= c;
  }
  return r;
}

// checks: nearest.nearest_w_nonnegative
TEST(NearestRotationTest, RotationIsItsOwnNearest) {
  const Quaternion q = normalize(Quaternion{0.3, -0.5, 0.7, 0.2});
  expect_near(nearest_rotation_quat(quat_to_matrix(q)), canonical(q), kEigenTol);
  EXPECT_EQ(nearest_rotation_quat(Mat3::identity()), Quaternion::identity());
}

// checks: nearest.accuracy
TEST(NearestRotationTest, PolarFactorOfRotationTimesSymmetric) {
  // M = R S with S symmetric positive definite (here diagonal): the nearest
  // rotation is R, whatever the stretch.
  const Quaternion q = normalize(Quaternion{0.9, 0.1, -0.3, 0.2});
  const Mat3 m = scaled_columns(quat_to_matrix(q), 2.0, 0.5, 7.0);
  expect_near(nearest_rotation_quat(m), canonical(q), kEigenTol);
}

// checks: nearest.matrix
TEST(NearestRotationTest, NoisyMatrixComesBackOrthonormal) {
  const Quaternion q = normalize(Quaternion{0.2, 0.8, -0.1, 0.5});
  Mat3 m = quat_to_matrix(q);
  m(0, 1) += 1e-3;
  m(2, 0) -= 2e-3;
  const Mat3 r = nearest_rotation(m);
  expect_near(transpose(r) * r, Mat3::identity(), kEigenTol);
  EXPECT_NEAR(determinant(r), 1.0, kEigenTol);
  EXPECT_LT(angular_distance(matrix_to_quat(r), q), 3e-3);
}

// s R has the nearest rotation R for every s > 0: the solver's stopping test
// once overflowed (s >= 1e155: the identity), K's sums overflowed (s near
// 1e308: NaN), and |M|_F underflowed (s <= 1e-163: the identity, and
// kNotUnique from the checked variant, for a subnormal times I too).
// checks: nearest.scale
TEST(NearestRotationTest, ScaledRotationAtAnyScale) {
  const Quaternion q = normalize(Quaternion{0.3, -0.5, 0.7, 0.2});
  const Mat3 r = quat_to_matrix(q);
  for (const double s : {1e-305, 1e-200, 1e-163, 1e155, 1e200, 1e300, 1e308,
                         std::numeric_limits<double>::max()}) {
    const Mat3 m = scaled_columns(r, s, s, s);
    expect_near(nearest_rotation_quat(m), canonical(q), kEigenTol);
    const auto checked = nearest_rotation_checked(m);
    ASSERT_TRUE(checked) << "scale " << s << ": " << checked.error().message;
    expect_near(checked.value(), canonical(q), kEigenTol);
  }
  for (const double s : {std::numeric_limits<double>::denorm_min(), 1e-320}) {
    const Mat3 m = scaled_columns(Mat3::identity(), s, s, s);
    EXPECT_EQ(nearest_rotation_quat(m), Quaternion::identity()) << "scale " << s;
    const auto checked = nearest_rotation_checked(m);
    ASSERT_TRUE(checked) << "scale " << s << ": " << checked.error().message;
    EXPECT_EQ(checked.value(), Quaternion::identity());
  }
}

bool is_nan(const Quaternion& q) {
  return std::isnan(q.w) && std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z);
}

// The doc: non-finite M gives NaN. An inf anywhere, or a NaN on the diagonal,
// once gave a finite rotation.
// checks: nearest.nan
TEST(NearestRotationTest, NonFiniteEntryGivesNaN) {
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    for (int entry = 0; entry < 9; ++entry) {
      Mat3 m = Mat3::identity();
      m(entry / 3, entry % 3) = bad;
      EXPECT_TRUE(is_nan(nearest_rotation_quat(m))) << bad << " at entry " << entry;
      const Mat3 r = nearest_rotation(m);
      for (const double e : r.row_major()) EXPECT_TRUE(std::isnan(e)) << bad << " at " << entry;
    }
  }
}

// checks: nearest.checked
TEST(NearestRotationCheckedTest, RejectsNonFiniteAndNonUnique) {
  Mat3 bad = Mat3::identity();
  bad(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(nearest_rotation_checked(bad).error().code, ErrorCode::kNonFinite);
  EXPECT_EQ(nearest_rotation_checked(Mat3{{0, 0, 0, 0, 0, 0, 0, 0, 0}}).error().code,
            ErrorCode::kNotUnique);
  // Rank one: every rotation about x's image direction is equally near.
  EXPECT_EQ(nearest_rotation_checked(Mat3{{1, 0, 0, 0, 0, 0, 0, 0, 0}}).error().code,
            ErrorCode::kNotUnique);
  EXPECT_TRUE(nearest_rotation_checked(Mat3::identity()).ok());
}

// checks: m2q.checked
TEST(MatrixToQuatCheckedTest, AcceptsRotationsRejectsTheRest) {
  const Quaternion q = normalize(Quaternion{0.2, 0.8, -0.1, 0.5});
  expect_near(matrix_to_quat_checked(quat_to_matrix(q)).value(), matrix_to_quat(quat_to_matrix(q)),
              0.0);
  Mat3 drifted = quat_to_matrix(q);
  drifted(0, 0) += 1e-6;
  EXPECT_EQ(matrix_to_quat_checked(drifted).error().code, ErrorCode::kNotOrthonormal);
  EXPECT_EQ(matrix_to_quat_checked(Mat3{{-1, 0, 0, 0, 1, 0, 0, 0, 1}}).error().code,
            ErrorCode::kReflection);
  Mat3 nan = Mat3::identity();
  nan(2, 2) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(matrix_to_quat_checked(nan).error().code, ErrorCode::kNonFinite);
  // Within the tolerance: accepted.
  Mat3 rounded = Mat3::identity();
  rounded(0, 0) += 1e-12;
  EXPECT_TRUE(matrix_to_quat_checked(rounded).ok());
}

// R^T R - I is looked at entry by entry: each column's length (a column
// scaled by 1 + d is off by ~2 d on the diagonal) and each pair of columns
// (column a sheared by h towards axis b is off by h at (a, b)), at 0.75
// and 1.5 times the stated tolerance, 1e-9 (so a threshold moved by x0.5 or
// by x2 shows).
constexpr double kStatedOrthonormalTolerance = 1e-9;
// checks: m2q.checked, tol.orthonormal
TEST(MatrixToQuatCheckedTest, EveryColumnLengthAndEveryPairIsLookedAt) {
  for (int a = 0; a < 3; ++a) {
    for (const auto& [factor, accepted] : {std::pair{0.75, true}, std::pair{1.5, false}}) {
      const double off = factor * kStatedOrthonormalTolerance;
      Mat3 longer = Mat3::identity();
      longer(a, a) = 1.0 + 0.5 * off;  // |column a|^2 - 1 = off, to rounding
      EXPECT_EQ(matrix_to_quat_checked(longer).ok(), accepted) << "column " << a << " " << off;
      for (int b = 0; b < 3; ++b) {
        if (b == a) continue;
        Mat3 sheared = Mat3::identity();
        sheared(b, a) = off;  // column a = e_a + off e_b: dot with column b is off
        const auto r = matrix_to_quat_checked(sheared);
        EXPECT_EQ(r.ok(), accepted) << "columns " << a << ", " << b << " " << off;
        if (!accepted && !r.ok()) { EXPECT_EQ(r.error().code, ErrorCode::kNotOrthonormal); }
      }
    }
  }
}

// checks: m2q.checked, result.message_names_input
TEST(MatrixToQuatCheckedTest, MessagesNameTheMatrixAndTheDeviation) {
  EXPECT_TRUE(testing::is_error(
      matrix_to_quat_checked(Mat3{{1, 0, 0, 0, 1, 0, 0, 0, 1.5}}), ErrorCode::kNotOrthonormal,
      "matrix_to_quat_checked: matrix [[1, 0, 0], [0, 1, 0], [0, 0, 1.5]] is not orthonormal "
      "(max |R^T R - I| = 1.25 > 1e-9); nearest_rotation finds the closest rotation"));
  EXPECT_TRUE(testing::is_error(
      matrix_to_quat_checked(Mat3{{1, 0, 0, 0, 1, 0, 0, 0, -1}}), ErrorCode::kReflection,
      "matrix_to_quat_checked: matrix [[1, 0, 0], [0, 1, 0], [0, 0, -1]] has determinant -1: a "
      "reflection, not a rotation"));
  EXPECT_TRUE(testing::is_error(
      nearest_rotation_checked(Mat3{{1, 0, 0, 0, 0, 0, 0, 0, 0}}), ErrorCode::kNotUnique,
      "nearest_rotation_checked: matrix [[1, 0, 0], [0, 0, 0], [0, 0, 0]] has no unique nearest "
      "rotation (relative gap 0.000000 below 1e-8)"));
}

// The gap is relative to |M|_F: diag(1.5, 1.5 g, 0) times any power of two
// s has the relative gap g (|M|_F = 1.5 s, to rounding), accepted at 1.5
// times the stated 1e-8 and refused at 0.75 of it whatever s. (An absolute
// gap of the exactly rescaled matrix, 1.5 g, would accept 0.75; one of M
// itself would refuse every small s; a threshold moved by x0.5 or x2 shows.)
constexpr double kStatedNearestMinGap = 1e-8;
// checks: nearest.checked_gap, nearest.checked
TEST(NearestRotationCheckedTest, TheGapIsRelativeAtEveryScale) {
  for (const int e : {-1000, -500, -60, 0, 60, 500, 1000}) {
    const double s = std::ldexp(1.5, e);
    for (const auto& [factor, accepted] : {std::pair{1.5, true}, std::pair{0.75, false}}) {
      const double g = factor * kStatedNearestMinGap;
      const auto r = nearest_rotation_checked(Mat3{{s, 0, 0, 0, s * g, 0, 0, 0, 0}});
      EXPECT_EQ(r.ok(), accepted) << "scale 2^" << e << " gap " << g;
      if (r.ok()) { EXPECT_EQ(r.value(), Quaternion::identity()) << "scale 2^" << e; }
    }
  }
}

// Where the nearest rotation is not unique, one is returned: unit, and the
// same bits on every call.
// checks: nearest.not_unique_deterministic
TEST(NearestRotationTest, NotUniqueGivesOneRotationDeterministically) {
  for (const Mat3& m : {Mat3{{0, 0, 0, 0, 0, 0, 0, 0, 0}}, Mat3{{1, 0, 0, 0, 0, 0, 0, 0, 0}},
                        Mat3{{0, 0, 0, 0, 0, 0, 0, 0, 2}}}) {
    const Quaternion q = nearest_rotation_quat(m);
    EXPECT_EQ(nearest_rotation_quat(m), q);
    EXPECT_NEAR(quat_norm(q), 1.0, kEigenTol);
    EXPECT_GE(q.w, 0.0);
  }
}

// w >= 0 (the doc), whatever sign the eigenvector came out with: 300 seeded
// rotations (drawn with either sign), each drifted by up to 1e-3 per entry,
// and scaled by 0.5 to 4.
// checks: nearest.nearest_w_nonnegative
TEST(NearestRotationTest, WIsNeverNegative) {
  std::mt19937_64 rng(72);
  for (int n = 0; n < 300; ++n) {
    Mat3 m = quat_to_matrix(random_unit_quaternion(rng));
    const double scale = 0.5 + 3.5 * uniform_unit_interval(rng);
    for (double& e : m.m) e = scale * (e + 2e-3 * (uniform_unit_interval(rng) - 0.5));
    EXPECT_GE(nearest_rotation_quat(m).w, 0.0) << "matrix " << n;
    const auto checked = nearest_rotation_checked(m);
    ASSERT_TRUE(checked) << checked.error().message;
    EXPECT_GE(checked.value().w, 0.0) << "matrix " << n;
  }
}

}  // namespace
}  // namespace transforms
