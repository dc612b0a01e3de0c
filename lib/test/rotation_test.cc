#include "transforms/rotation.h"

#include <cmath>

#include "expect.h"

namespace transforms {
namespace {

const double kSqrtHalf = std::sqrt(0.5);

// checks: rot.quat_to_matrix
TEST(QuatToMatrixTest, YawQuarterTurn) {
  // +90 degrees about z: x -> y, y -> -x.
  const Mat3 r = quat_to_matrix(Quaternion{kSqrtHalf, 0, 0, kSqrtHalf});
  expect_near(r, Mat3{{0, -1, 0, 1, 0, 0, 0, 0, 1}}, kUnitTol);
}

TEST(QuatToMatrixTest, IdentityIsExact) {
  EXPECT_EQ(quat_to_matrix(Quaternion::identity()), Mat3::identity());
}

// checks: rot.quat_to_matrix
TEST(QuatToMatrixTest, HalfTurnAboutX) {
  expect_near(quat_to_matrix(Quaternion{0, 1, 0, 0}), Mat3{{1, 0, 0, 0, -1, 0, 0, 0, -1}}, 0.0);
}

// checks: rot.matrix_to_quat_inverts
TEST(MatrixToQuatTest, EveryBranch) {
  // One rotation per branch: trace > 0 (w largest), then x, y, z largest
  // (half turns about each axis, trace = -1).
  const Quaternion cases[] = {
      Quaternion{kSqrtHalf, 0, 0, kSqrtHalf},
      Quaternion{0, 1, 0, 0},
      Quaternion{0, 0, 1, 0},
      Quaternion{0, 0, 0, 1},
      normalize(Quaternion{0.1, 0.7, -0.6, 0.2}),
      normalize(Quaternion{0.1, -0.2, 0.9, 0.3}),
      normalize(Quaternion{-0.05, 0.3, 0.2, -0.9}),
  };
  for (const Quaternion& q : cases) {
    const Quaternion back = matrix_to_quat(quat_to_matrix(q));
    // Same rotation up to sign.
    expect_near(canonical(back), canonical(q), 2 * kUnitTol);
  }
}

// checks: rot.rotate_vector_sandwich
TEST(RotateVectorTest, YawQuarterTurn) {
  const Quaternion q = yaw_quaternion(pi / 2);
  expect_near(rotate_vector(q, Vec3{1, 0, 0}), Vec3{0, 1, 0}, kUnitTol);
  expect_near(rotate_vector_fast(q, Vec3{1, 0, 0}), Vec3{0, 1, 0}, kUnitTol);
  expect_near(rotate_vector(q, Vec3{0, 0, 2}), Vec3{0, 0, 2}, kUnitTol);
}

// checks: rot.rotate_vector_sandwich
TEST(RotateVectorTest, ThirdOfATurnAboutDiagonalPermutesAxes) {
  // 120 degrees about (1,1,1)/sqrt(3) sends x -> y -> z -> x.
  const Quaternion q{0.5, 0.5, 0.5, 0.5};
  expect_near(rotate_vector(q, Vec3{1, 0, 0}), Vec3{0, 1, 0}, kUnitTol);
  expect_near(rotate_vector(q, Vec3{0, 1, 0}), Vec3{0, 0, 1}, kUnitTol);
  expect_near(rotate_vector_fast(q, Vec3{0, 0, 1}), Vec3{1, 0, 0}, kUnitTol);
}

// checks: rot.by_matrix, rot.by_matrix_transpose
TEST(RotateByMatrixTest, AndItsTranspose) {
  const Mat3 r{{0, -1, 0, 1, 0, 0, 0, 0, 1}};
  EXPECT_EQ(rotate_by_matrix(r, Vec3{1, 2, 3}), (Vec3{-2, 1, 3}));
  EXPECT_EQ(rotate_by_matrix_transpose(r, Vec3{-2, 1, 3}), (Vec3{1, 2, 3}));
}

// checks: rot.axis_angle
TEST(AxisAngleToQuatTest, HalfAngle) {
  expect_near(axis_angle_to_quat(Vec3{0, 1, 0}, pi / 3),
              Quaternion{std::cos(pi / 6), 0, std::sin(pi / 6), 0}, kUnitTol);
  EXPECT_EQ(axis_angle_to_quat(Vec3{0, 0, 0}, 0.0), Quaternion::identity());
}

// checks: rot.yaw
TEST(YawQuaternionTest, IsAboutZ) {
  const Quaternion q = yaw_quaternion(0.9);
  EXPECT_EQ(q.x, 0.0);
  EXPECT_EQ(q.y, 0.0);
  EXPECT_NEAR(2 * std::atan2(q.z, q.w), 0.9, kUnitTol);
}

// checks: rot.z_to_vec_tiny_identity, rot.z_to_vec_antiparallel
TEST(QuatZ2VecTest, SpecialDirections) {
  EXPECT_EQ(quat_z_to_vec(Vec3{0, 0, 5}), Quaternion::identity());
  EXPECT_EQ(quat_z_to_vec(Vec3{0, 0, -5}), (Quaternion{0, 1, 0, 0}));
  EXPECT_EQ(quat_z_to_vec(Vec3{0, 0, 0}), Quaternion::identity());
}

// checks: rot.z_to_vec
TEST(QuatZ2VecTest, TakesZToTheDirection) {
  for (const Vec3& v : {Vec3{1, 0, 0}, Vec3{0, -3, 0}, Vec3{1, 2, -3}, Vec3{-1e-3, 2e-3, 1}}) {
    const Quaternion q = quat_z_to_vec(v);
    expect_near(rotate_vector(q, Vec3{0, 0, 1}), (1.0 / norm(v)) * v, 2 * kUnitTol);
  }
}

// For a non-unit q the result is the documented expression v + 2 u x (u x v
// + w v), not |q|^2 R v: q = 2 * (quarter turn about z) turns x into
// x + 2 u x (u x x + w x) with u = (0, 0, sqrt 2), w = sqrt 2.
// checks: rot.rotate_vector_non_unit
TEST(RotateVectorTest, NonUnitIsTheDocumentedExpression) {
#ifndef NDEBUG
  GTEST_SKIP() << "a Debug build aborts on a non-unit quaternion (debug_abort_test)";
#endif
  const double s = std::sqrt(2.0);
  const Quaternion q{s, 0.0, 0.0, s};  // |q| = 2
  const Vec3 v{1.0, 0.5, -0.25};
  const Vec3 u = q.vec();
  const Vec3 expected = v + 2.0 * cross(u, cross(u, v) + q.w * v);
  expect_near(rotate_vector(q, v), expected, 16 * kUnitTol);
}

}  // namespace
}  // namespace transforms
