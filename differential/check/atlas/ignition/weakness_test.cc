// ignition-math 6's weaknesses that transforms_check found through the
// atlas adapter (adapter.cc), confirmed here on the library alone. Each test
// pins the library's current answer: it passes while the weakness is there.
#include <gtest/gtest.h>

#include <cmath>

#include <ignition/math/Matrix3.hh>
#include <ignition/math/Quaternion.hh>
#include <ignition/math/Vector3.hh>

namespace {

using ignition::math::Matrix3d;
using ignition::math::Quaterniond;
using ignition::math::Vector3d;

// The checker's absolute tolerance (differential/check/src/checks.h): a
// handful of roundings of numbers of size 1.
constexpr double kDoubleTolerance = 1e-12;

// Log() of cos(A) + sin(A) n answers sin(A) n instead of A n when
// |sin(A)| < 1e-3 (its "sin(A)/A has limit 1" shortcut): off by about A^3 / 6.
TEST(IgnitionLog, SmallAngleAnswersTheSineNotTheAngle) {
  const double half_angle = 9.5e-4;  // a turn of 1.9e-3 rad about +x
  const Quaterniond q(std::cos(half_angle), std::sin(half_angle), 0, 0);
  const Quaterniond log = q.Log();
  EXPECT_EQ(log.X(), q.X());  // the sine, unchanged
  const double error = half_angle - log.X();
  EXPECT_GT(error, 100 * kDoubleTolerance);  // 1.4e-10
  EXPECT_NEAR(error, std::pow(half_angle, 3) / 6, 1e-13);
}

// From2Axes treats two vectors as opposite when cos + 1 < 1e-6, i.e. up to
// about 1.4e-3 rad away from antiparallel: it then answers a half turn, which
// misses the target by that angle.
TEST(IgnitionFrom2Axes, NearlyOppositeVectorsGetAHalfTurn) {
  const double off_opposite = 1e-3;  // rad away from -z
  const Vector3d target(std::sin(off_opposite), 0, -std::cos(off_opposite));
  Quaterniond q;
  q.From2Axes(Vector3d::UnitZ, target);
  EXPECT_EQ(q.W(), 0);  // the half-turn branch
  const Vector3d turned = q.RotateVector(Vector3d::UnitZ);
  EXPECT_GT((turned - target).Length(), 0.5 * off_opposite);
}

// Quaternion(Matrix3) does not normalise: a matrix drifted by 1e-6 (as after
// many products) gives a quaternion off unit length by about the drift. The
// header says the matrix "must be orthogonal, the function doesn't check it".
TEST(IgnitionQuaternionFromMatrix, DriftedMatrixGivesANonUnitQuaternion) {
  constexpr double kDrift = 1e-6;
  const Matrix3d drifted = Matrix3d::Identity * (1 + kDrift);
  const Quaterniond q(drifted);
  const double norm = std::sqrt(q.W() * q.W() + q.X() * q.X() + q.Y() * q.Y() + q.Z() * q.Z());
  EXPECT_GT(std::abs(norm - 1), 0.1 * kDrift);  // 3.75e-7
}

}  // namespace
