// Eigen 3.4's weaknesses that transforms_check found through the atlas
// adapter (adapter.cc), confirmed here on the library alone. Each test pins
// the library's current answer: it passes while the weakness is there.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

namespace {

// The checker's absolute tolerance (differential/check/src/checks.h): a
// handful of roundings of numbers of size 1.
constexpr double kDoubleTolerance = 1e-12;

// FromTwoVectors(a, b) for b within a few 1e-6 rad of -a but outside its
// SVD branch (taken when cos < -1 + 1e-12): the general formula divides by
// sqrt(2 (1 + cos)), and 1 + cos has lost all but a few digits, so the
// answer is neither unit nor the turn onto b.
TEST(EigenFromTwoVectors, NearlyOppositeLosesUnitLengthAndDirection) {
  const Eigen::Vector3d target(2e-6, 0, -1);
  const Eigen::Quaterniond q =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), target);
  EXPECT_GT(std::abs(q.norm() - 1), 1e6 * kDoubleTolerance);  // 1.1e-5
  const Eigen::Vector3d turned = q * Eigen::Vector3d::UnitZ();
  EXPECT_GT((turned - target.normalized()).norm(), 1e6 * kDoubleTolerance);  // 4.4e-5
}

// Quaternion(Matrix3d) does not normalise: a matrix drifted by 1e-6 gives a
// quaternion off unit length by about the drift (the documentation asks for
// a rotation matrix).
TEST(EigenQuaternionFromMatrix, DriftedMatrixGivesANonUnitQuaternion) {
  constexpr double kDrift = 1e-6;
  const Eigen::Matrix3d drifted = (1 + kDrift) * Eigen::Matrix3d::Identity();
  const Eigen::Quaterniond q(drifted);
  EXPECT_GT(std::abs(q.norm() - 1), 0.1 * kDrift);  // 3.75e-7
}

}  // namespace
