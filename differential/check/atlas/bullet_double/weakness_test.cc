// Bullet 3.24 LinearMath's weaknesses (double build, so that none of them is
// single rounding) that transforms_check found through the atlas adapter,
// confirmed here by calling Bullet directly: each test states the input,
// Bullet's answer (measured on Debian 12, amd64) and the true one, and
// passes while Bullet still answers so. One test per weakness. The float
// build runs the same code.
#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btTransformUtil.h>
#include <LinearMath/btVector3.h>

#include <gtest/gtest.h>

#include <cmath>

namespace {

// transforms_check's kAbsoluteTolerance: an answer further than this from
// the true one fails there.
constexpr double kCheckerTolerance = 1e-12;
// Bullet's answer as recorded; its last bits may move with libm, its leading
// nine digits (what the witness is about) do not.
constexpr double kRecordTolerance = 1e-9;

// Bullet takes quaternions (x, y, z, w); the witnesses are written [w, x, y, z].
btQuaternion from_wxyz(double w, double x, double y, double z) { return btQuaternion(x, y, z, w); }

}  // namespace

// getRotation does not normalise: a matrix that drifted by 1e-6 from a
// rotation gives a quaternion 1.4e-7 short of unit (the checker's fixed
// drifted case).
TEST(BulletGetRotation, DriftedMatrixGivesNonUnitQuaternion) {
  const btMatrix3x3 drifted(0.9999993343381361, 5.879376894299417e-07, -9.158622477475999e-07,
                            -2.5428216901361077e-07, 0.9999993547389274, 5.477269135169069e-07,
                            -4.087258264769566e-07, 2.598683089973881e-07, 1.0000001906446094);
  btQuaternion q;
  drifted.getRotation(q);
  constexpr double kBulletNorm = 0.9999998599651994;
  constexpr double kTrueNorm = 1.0;
  EXPECT_NEAR(q.length(), kBulletNorm, kRecordTolerance);
  EXPECT_GT(std::fabs(q.length() - kTrueNorm), kCheckerTolerance);
}

// shortestArcQuat(+z, v) for v 1.4e-9 rad from -z: 1 + cos is below
// SIMD_EPSILON, so Bullet answers a half turn about an axis of its choice,
// which turns +z onto -z exactly, 1.4e-9 away from v.
TEST(BulletShortestArcQuat, NearAntipodalAnswersExactHalfTurn) {
  const btVector3 v = btVector3(1.5976207732190103e-05, -2.2590153218775785e-06, -11531.632053533596).normalized();
  const btQuaternion q = shortestArcQuat(btVector3(0, 0, 1), v);
  EXPECT_NEAR(q.w(), 0.0, kRecordTolerance);  // Bullet's answer: [w, x, y, z] = [0, 0, -1, 0], a half turn about y
  EXPECT_NEAR(q.y(), -1.0, kRecordTolerance);
  const btVector3 turned = quatRotate(q, btVector3(0, 0, 1));  // the true answer turns +z onto v
  EXPECT_GT((turned - v).length(), kCheckerTolerance);
}

// calculateDiffAxisAngleQuaternion (behind calculateVelocityQuaternion)
// takes the angle as 2 acos(w): a rotation by 2.03e-8 rad comes out 0.
TEST(BulletCalculateDiffAxisAngleQuaternion, TinyAngleBecomesZero) {
  btVector3 axis;
  btScalar angle;
  btTransformUtil::calculateDiffAxisAngleQuaternion(btQuaternion::getIdentity(),
                                                    from_wxyz(-1.0, -1.0125742041488484e-08, 0.0, 0.0), axis, angle);
  constexpr double kTrueAngle = 2.0251484045274992e-08;  // 2 asin(|v|)
  EXPECT_NEAR(angle, 0.0, kRecordTolerance);
  EXPECT_GT(std::fabs(angle - kTrueAngle), kCheckerTolerance);
}

// angleShortestPath is 2 acos(a . b): two orientations 2.7e-14 rad apart
// come out 4.2e-8 apart (acos of the rounded dot product).
TEST(BulletAngleShortestPath, TinyAngleLosesPrecision) {
  const btQuaternion a = from_wxyz(0.3219442328666848, 0.028275787917867907, 0.14966702641221438, -0.9344261190412173);
  const btQuaternion b = from_wxyz(0.32194423286668594, 0.02827578791786215, 0.1496670264122026, -0.934426119041219);
  constexpr double kBulletAngle = 4.2146848510894035e-08;
  constexpr double kTrueAngle = 2.6564250101829003e-14;  // 2 atan2(|v|, |w|) of a* b
  EXPECT_NEAR(a.angleShortestPath(b), kBulletAngle, kRecordTolerance);
  EXPECT_GT(std::fabs(a.angleShortestPath(b) - kTrueAngle), kCheckerTolerance);
}

// getEulerZYX snaps the pitch to +-pi/2 (and the roll to 0) once
// |sin(pitch)| >= 0.99999, i.e. within 4.5e-3 rad of gimbal lock: the
// angles of (yaw 0.7, pitch pi/2 - 1e-3, roll 0.3) do not rebuild it.
TEST(BulletGetEulerZYX, NearGimbalLockSnaps) {
  btQuaternion q;
  q.setEulerZYX(0.7, M_PI / 2 - 1e-3, 0.3);
  btScalar yaw, pitch, roll;
  q.getEulerZYX(yaw, pitch, roll);
  EXPECT_NEAR(pitch, M_PI / 2, kRecordTolerance);  // Bullet's answer: pitch exactly pi/2, roll 0
  EXPECT_NEAR(roll, 0.0, kRecordTolerance);
  btQuaternion rebuilt;  // the true answer: angles that rebuild q, e.g. (0.7, pi/2 - 1e-3, 0.3)
  rebuilt.setEulerZYX(yaw, pitch, roll);
  const double distance = std::fmin((q - rebuilt).length(), (q + rebuilt).length());
  EXPECT_GT(distance, kCheckerTolerance);
}
