// ROS tf2 0.7 LinearMath's weaknesses that transforms_check found through the
// atlas adapter, confirmed here by calling tf2 directly: each test states the
// input, tf2's answer (measured on Debian 12, amd64) and the true one, and
// passes while tf2 still answers so. One test per weakness.
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Vector3.h>

#include <gtest/gtest.h>

#include <cmath>

namespace {

// transforms_check's kAbsoluteTolerance: an answer further than this from
// the true one fails there.
constexpr double kCheckerTolerance = 1e-12;
// tf2's answer as recorded; its last bits may move with libm, its leading
// nine digits (what the witness is about) do not.
constexpr double kRecordTolerance = 1e-9;

// tf2 takes quaternions (x, y, z, w); the witnesses are written [w, x, y, z].
tf2::Quaternion from_wxyz(double w, double x, double y, double z) { return tf2::Quaternion(x, y, z, w); }

}  // namespace

// Matrix3x3::getRotation does not normalise: a matrix that drifted by 1e-6
// from a rotation gives a quaternion 1.4e-7 short of unit (the checker's
// fixed drifted case).
TEST(Tf2GetRotation, DriftedMatrixGivesNonUnitQuaternion) {
  const tf2::Matrix3x3 drifted(0.9999993343381361, 5.879376894299417e-07, -9.158622477475999e-07,
                               -2.5428216901361077e-07, 0.9999993547389274, 5.477269135169069e-07,
                               -4.087258264769566e-07, 2.598683089973881e-07, 1.0000001906446094);
  tf2::Quaternion q;
  drifted.getRotation(q);
  constexpr double kTf2Norm = 0.9999998599651994;
  constexpr double kTrueNorm = 1.0;
  EXPECT_NEAR(q.length(), kTf2Norm, kRecordTolerance);
  EXPECT_GT(std::fabs(q.length() - kTrueNorm), kCheckerTolerance);
}

// shortestArcQuat(+z, v) for v 1.4e-9 rad from -z: 1 + cos is below
// TF2SIMD_EPSILON, so tf2 answers a half turn about an axis of its choice,
// which turns +z onto -z exactly, 1.4e-9 away from v.
TEST(Tf2ShortestArcQuat, NearAntipodalAnswersExactHalfTurn) {
  const tf2::Vector3 v = tf2::Vector3(1.5976207732190103e-05, -2.2590153218775785e-06, -11531.632053533596).normalized();
  const tf2::Quaternion q = tf2::shortestArcQuat(tf2::Vector3(0, 0, 1), v);
  EXPECT_NEAR(q.w(), 0.0, kRecordTolerance);  // tf2's answer: [w, x, y, z] = [0, 0, -1, 0]
  EXPECT_NEAR(q.y(), -1.0, kRecordTolerance);
  const tf2::Vector3 turned = tf2::quatRotate(q, tf2::Vector3(0, 0, 1));  // the true answer turns +z onto v
  EXPECT_GT((turned - v).length(), kCheckerTolerance);
}

// getAngleShortestPath is 2 acos(|w|): a rotation by 1.0e-8 rad comes out 0
// (and getAxis answers (1, 0, 0) below its 10 epsilon cut).
TEST(Tf2GetAngleShortestPath, TinyAngleBecomesZero) {
  const tf2::Quaternion q = from_wxyz(1.0, -2.9954928133584747e-09, -3.6690249724793533e-09, -1.601648699447108e-09);
  const double half = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  const double true_angle = 2.0 * std::atan2(half, q.w());  // 1.0e-8
  EXPECT_NEAR(q.getAngleShortestPath(), 0.0, kRecordTolerance);
  EXPECT_GT(std::fabs(q.getAngleShortestPath() - true_angle), kCheckerTolerance);
}

// angleShortestPath is 2 acos(a . b): two orientations 2.7e-14 rad apart
// come out 4.2e-8 apart (acos of the rounded dot product).
TEST(Tf2AngleShortestPath, TinyAngleLosesPrecision) {
  const tf2::Quaternion a = from_wxyz(0.3219442328666848, 0.028275787917867907, 0.14966702641221438, -0.9344261190412173);
  const tf2::Quaternion b = from_wxyz(0.32194423286668594, 0.02827578791786215, 0.1496670264122026, -0.934426119041219);
  constexpr double kTf2Angle = 4.2146848510894035e-08;
  constexpr double kTrueAngle = 2.6564250101829003e-14;  // 2 atan2(|v|, |w|) of a* b
  EXPECT_NEAR(tf2::angleShortestPath(a, b), kTf2Angle, kRecordTolerance);
  EXPECT_GT(std::fabs(tf2::angleShortestPath(a, b) - kTrueAngle), kCheckerTolerance);
}

// getRPY at gimbal lock: a quarter turn about -y (pitch -pi/2 exactly, the
// checker's axis-aligned sample) comes back as (pi, -pi/2, 0), which rebuilds
// a quarter turn about +x: the locked branch takes roll from
// atan2(m[2][1], m[2][2]), both of which are zero at the lock (here
// atan2(0, -0) = pi).
TEST(Tf2GetRPY, GimbalLockDoesNotRebuild) {
  const tf2::Quaternion q = from_wxyz(0.7071067811865475, -0.0, -0.7071067811865476, -0.0);
  double roll, pitch, yaw;
  tf2::Matrix3x3(q).getRPY(roll, pitch, yaw);
  tf2::Quaternion rebuilt;
  rebuilt.setRPY(roll, pitch, yaw);
  EXPECT_NEAR(roll, M_PI, kRecordTolerance);  // tf2's answer: (pi, -pi/2, 0)
  EXPECT_NEAR(pitch, -M_PI / 2, kRecordTolerance);
  EXPECT_NEAR(yaw, 0.0, kRecordTolerance);
  // The true answer is any angles that rebuild q up to sign, e.g. (0, -pi/2,
  // 0); tf2's rebuild [w, x, y, z] = [4.3e-17, 0.7071, -4.3e-17, 0.7071].
  const double distance = std::fmin((q - rebuilt).length(), (q + rebuilt).length());
  constexpr double kTf2Distance = 1.4142135623730951;
  EXPECT_NEAR(distance, kTf2Distance, kRecordTolerance);
  EXPECT_GT(distance, kCheckerTolerance);
}
