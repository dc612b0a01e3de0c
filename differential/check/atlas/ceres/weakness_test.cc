// ceres 2.1 rotation.h's weaknesses that transforms_check found through the
// atlas adapter (adapter.cc), confirmed here on the library alone. Each test
// pins the library's current answer: it passes while the weakness is there.
#include <gtest/gtest.h>

#include <cmath>

#include <ceres/rotation.h>

namespace {

// The checker's absolute tolerance (differential/check/src/checks.h): a
// handful of roundings of numbers of size 1.
constexpr double kDoubleTolerance = 1e-12;

// RotationMatrixToQuaternion does not normalise: a matrix drifted by 1e-6
// gives a quaternion off unit length by about the drift.
TEST(CeresRotationMatrixToQuaternion, DriftedMatrixGivesANonUnitQuaternion) {
  constexpr double kDrift = 1e-6;
  const double drifted[9] = {1 + kDrift, 0, 0, 0, 1 + kDrift, 0, 0, 0, 1 + kDrift};
  double q[4];
  ceres::RotationMatrixToQuaternion(ceres::RowMajorAdapter3x3(drifted), q);
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  EXPECT_GT(std::abs(norm - 1), 0.1 * kDrift);  // 3.75e-7
}

// AngleAxisToQuaternion takes one vector, angle times axis: for a large
// angle the vector's norm is the angle only to its last bits (each product
// rounds), so the half angle the quaternion is built from is off by about
// 1e-16 of the angle. A limit of the representation, not a slip: the
// checker's (axis, angle) input cannot cross it exactly.
TEST(CeresAngleAxisToQuaternion, LargeAngleLosesTheAnglesLowBits) {
  const double axis[3] = {0.9074142057237589, 0.30144234337450265, 0.29280022689815};
  const double angle = 386899.01177242625;  // the checker's sample 936 (seed 0)
  const double angle_axis[3] = {angle * axis[0], angle * axis[1], angle * axis[2]};
  double q[4];
  ceres::AngleAxisToQuaternion(angle_axis, q);
  const double true_w = std::cos(angle / 2);
  EXPECT_GT(std::abs(q[0] - true_w), kDoubleTolerance);  // 9.8e-12
}

}  // namespace
