// MRPT 2.5 mrpt-math's weaknesses found through the atlas adapter
// (adapter.cc), confirmed here on the library alone. Each test pins the
// library's current answer: it passes while the weakness is there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <mrpt/math/CQuaternion.h>
#include <mrpt/math/CVectorFixed.h>
#include <mrpt/math/TPose3D.h>

namespace {

using mrpt::math::CQuaternionDouble;

// The checker's absolute tolerance (differential/check/src/checks.h): a
// handful of roundings of numbers of size 1.
constexpr double kDoubleTolerance = 1e-12;

CQuaternionDouble turn_about_x(double half_angle) {
  CQuaternionDouble q(mrpt::math::UNINITIALIZED_QUATERNION);
  q[0] = std::cos(half_angle);
  q[1] = std::sin(half_angle);
  q[2] = 0;
  q[3] = 0;
  return q;
}

// ln() is 2 acos(w) / |xyz| times xyz once |xyz| >= 1e-7: acos near 1 turns
// w's rounding (1e-16) into an angle error of about 1e-16 / |xyz|.
TEST(MrptQuaternionLn, SmallAngleLosesDigitsToAcos) {
  const double half_angle = 1.5e-7;
  mrpt::math::CVectorFixed<double, 3> log;
  turn_about_x(half_angle).ln_noresize(log);
  EXPECT_GT(std::abs(log[0] - 2 * half_angle), 100 * kDoubleTolerance);  // 4.9e-10
}

// rpy() snaps pitch to exactly +90 degrees (roll 0) once w y - x z > 0.49999,
// i.e. for any pitch above about 89.64 degrees: the angles then rebuild
// another rotation.
TEST(MrptQuaternionRpy, PitchNearNinetyDegreesIsSnapped) {
  const double yaw = 0.3, pitch = 89.7 * M_PI / 180, roll = 0.2;
  CQuaternionDouble q;
  mrpt::math::TPose3D(0, 0, 0, yaw, pitch, roll).getAsQuaternion(q);
  double got_roll = 0, got_pitch = 0, got_yaw = 0;
  q.rpy(got_roll, got_pitch, got_yaw);
  EXPECT_EQ(got_pitch, 0.5 * M_PI);
  EXPECT_EQ(got_roll, 0);
  CQuaternionDouble rebuilt;
  mrpt::math::TPose3D(0, 0, 0, got_yaw, got_pitch, got_roll).getAsQuaternion(rebuilt);
  double difference = 0;  // both have w >= 0 (getAsQuaternion's sign)
  for (int i = 0; i < 4; ++i) difference = std::max(difference, std::abs(q[i] - rebuilt[i]));
  EXPECT_GT(difference, 1e-4);  // 1.8e-3
}

// exp() takes one vector, angle times axis: for a large angle the vector's
// norm is the angle only to its last bits, so the half angle is off by about
// 1e-16 of the angle. A limit of the representation, not a slip.
TEST(MrptQuaternionExp, LargeAngleLosesTheAnglesLowBits) {
  const double axis[3] = {0.9074142057237589, 0.30144234337450265, 0.29280022689815};
  const double angle = 386899.01177242625;  // the checker's sample 936 (seed 0)
  mrpt::math::CVectorFixed<double, 3> rotation_vector;
  for (int i = 0; i < 3; ++i) rotation_vector[i] = angle * axis[i];
  const CQuaternionDouble q = CQuaternionDouble::exp(rotation_vector);
  EXPECT_GT(std::abs(q[0] - std::cos(angle / 2)), kDoubleTolerance);
}

}  // namespace
