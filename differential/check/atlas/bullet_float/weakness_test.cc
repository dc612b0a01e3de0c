// Bullet 3.24 LinearMath's weaknesses in Debian's default build (btScalar
// float) that transforms_check found through the atlas adapter and that
// single precision alone does not explain, confirmed here by calling Bullet
// directly. They are the double build's (../bullet_double/weakness_test.cc),
// made far larger by float: a threshold or an acos that costs sqrt(eps) of
// the digits costs 3.5e-4 rad in float. Each test states the input, Bullet's
// answer (measured on Debian 12, amd64) and the true one, and passes while
// Bullet still answers so; a twin computes the answer in float another way
// and gets it.
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btTransformUtil.h>
#include <LinearMath/btVector3.h>

#include <gtest/gtest.h>

#include <cmath>

namespace {

static_assert(sizeof(btScalar) == sizeof(float), "this test is of the float build");

// Single precision's reach for an answer of size 1 after a few operations:
// the checker's single-precision agreement (1e-5 relative) is ten times it.
constexpr float kSingleTolerance = 1e-6f;
// Bullet's answer as recorded; the last float bits may move with libm.
constexpr float kRecordTolerance = 1e-6f;

// Bullet takes quaternions (x, y, z, w); the witnesses are written [w, x, y, z].
btQuaternion from_wxyz(double w, double x, double y, double z) {
  return btQuaternion(btScalar(x), btScalar(y), btScalar(z), btScalar(w));
}

}  // namespace

// shortestArcQuat(+z, v) answers a half turn about an axis of its choice
// once 1 + z . v is below FLT_EPSILON, within about 4.9e-4 rad of
// antiparallel: for v 3e-4 rad from -z (float keeps that: v.x is 3e-4)
// Bullet answers [0, 0, -1, 0], which turns +z onto -z, 3e-4 from v. The
// checker's witness (its sample 1065, v 6.5e-6 rad from -z) answers the same.
TEST(BulletFloatShortestArcQuat, NearAntiparallelAnswersAHalfTurn) {
  const double off = 3e-4;
  const btVector3 v(btScalar(std::sin(off)), 0, btScalar(-std::cos(off)));
  const btQuaternion q = shortestArcQuat(btVector3(0, 0, 1), v);
  EXPECT_EQ(q.w(), 0.0f);  // Bullet's answer: [w, x, y, z] = [0, 0, -1, 0]
  EXPECT_NEAR(q.y(), -1.0f, kRecordTolerance);
  const btVector3 turned = quatRotate(q, btVector3(0, 0, 1));  // the true answer turns +z onto v
  EXPECT_GT((turned - v).length(), 100 * kSingleTolerance);
}

// Just outside that branch the answer is not unit: s = sqrt(2 (1 + d))
// carries 1 + d's cancellation, so for v 5e-4 rad from -z Bullet answers a
// quaternion of norm 1.024, which stretches +z by as much.
TEST(BulletFloatShortestArcQuat, JustOutsideTheBranchAnswersNonUnit) {
  const double off = 5e-4;
  const btVector3 v(btScalar(std::sin(off)), 0, btScalar(-std::cos(off)));
  const btQuaternion q = shortestArcQuat(btVector3(0, 0, 1), v);
  constexpr float kBulletNorm = 1.02399993f;
  EXPECT_NEAR(q.length(), kBulletNorm, kRecordTolerance);
  EXPECT_GT(std::fabs(q.length() - 1.0f), 1000 * kSingleTolerance);
}

// Their twin in float: the shortest arc from the angle atan2(|z x v|, z . v)
// and the axis z x v turns +z onto the same float v to float accuracy.
TEST(BulletFloatShortestArcQuat, NearAntiparallelIsWithinFloatsReach) {
  for (const double off : {3e-4, 5e-4}) {
    const btVector3 z(0, 0, 1);
    const btVector3 v(btScalar(std::sin(off)), 0, btScalar(-std::cos(off)));
    const btVector3 cross = z.cross(v);
    const btQuaternion q(cross.normalized(), std::atan2(cross.length(), z.dot(v)));
    EXPECT_LT((quatRotate(q, z) - v).length(), 10 * kSingleTolerance);
  }
}

// angleShortestPath is 2 acos(|a . b|): two orientations 1e-8 rad apart (the
// checker's angular_distance sample 992, a and b of opposite signs) have a
// dot product that is 1 - 2^-24 in float, and come out 6.9e-4 rad apart.
TEST(BulletFloatAngleShortestPath, TinyAngleComesOutAsAcosOfOneUlp) {
  const btQuaternion a = from_wxyz(-0.33761330645584625, -0.19289677897032637, -0.3326130382526167, 0.8591720751695713);
  const btQuaternion b = from_wxyz(0.33761330549136226, 0.19289678065839289, 0.33261303395675634, -0.8591720768326365);
  constexpr float kBulletAngle = 6.90533954e-4f;
  constexpr float kTrueAngle = 9.999999939225292e-09f;  // the checker's twin, in double
  EXPECT_NEAR(a.angleShortestPath(b), kBulletAngle, kRecordTolerance * kBulletAngle);
  EXPECT_GT(a.angleShortestPath(b) - kTrueAngle, 100 * kSingleTolerance);
}

// calculateDiffAxisAngleQuaternion (behind calculateVelocityQuaternion, the
// glue's quat_log, quat_to_vel and sub_quat) takes the angle as 2 acos(w):
// a turn of 2.89e-4 rad about x (the checker's quat_log sample 85) has
// |w| = 0.99999999, which is 1 in float, and comes out as angle 0, although
// x = 1.44e-4 carries it.
TEST(BulletFloatCalculateDiffAxisAngleQuaternion, SmallAngleBecomesZero) {
  const btQuaternion q = from_wxyz(-0.9999999895751788, 0.0001443940519882203, 0, 0);
  constexpr float kTrueAngle = 2.887881049797869e-4f;  // 2 atan2(|x|, |w|)
  btVector3 axis;
  btScalar angle;
  btTransformUtil::calculateDiffAxisAngleQuaternion(btQuaternion::getIdentity(), q, axis, angle);
  EXPECT_EQ(angle, 0.0f);
  EXPECT_GT(kTrueAngle - angle, 1000 * kSingleTolerance * kTrueAngle);
}

// Their twin in float: atan2 of the same float quaternion keeps the angle.
TEST(BulletFloatCalculateDiffAxisAngleQuaternion, SmallAngleIsWithinFloatsReach) {
  const btQuaternion q = from_wxyz(-0.9999999895751788, 0.0001443940519882203, 0, 0);
  constexpr float kTrueAngle = 2.887881049797869e-4f;
  const float angle = 2 * std::atan2(std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z()), std::fabs(q.w()));
  EXPECT_NEAR(angle, kTrueAngle, kSingleTolerance * kTrueAngle);
}
