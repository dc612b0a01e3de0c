// OGRE 1.12's weaknesses beyond single precision that transforms_check found
// through the atlas adapter (adapter.cc), confirmed here by calling OGRE
// directly (Debian 12's build: Real and Quaternion are float). Each test
// states the input, OGRE's answer (measured on Debian 12, amd64) and the
// true one, and passes while OGRE still answers so; where the loss could be
// mistaken for float's own, a twin computes the answer in float another way
// and gets it.
#include <OgreMath.h>
#include <OgreMatrix3.h>
#include <OgreQuaternion.h>
#include <OgreVector.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

// Single precision's reach for an answer of size 1 after a few operations:
// the checker's single-precision agreement (1e-5 relative) is ten times it.
constexpr float kSingleTolerance = 1e-6f;
// OGRE's answer as recorded; the last float bits may move with libm.
constexpr float kRecordTolerance = 1e-6f;

// The largest component difference of two rotations, up to the sign.
float quaternion_difference(const Ogre::Quaternion& a, const Ogre::Quaternion& b) {
  float same = 0, opposite = 0;
  for (int i = 0; i < 4; ++i) {
    same = std::max(same, std::fabs(a[i] - b[i]));
    opposite = std::max(opposite, std::fabs(a[i] + b[i]));
  }
  return std::min(same, opposite);
}

// The rotation that ToEulerAnglesYXZ's angles of q's matrix rebuild.
Ogre::Quaternion rebuilt_from_yxz(const Ogre::Quaternion& q) {
  Ogre::Matrix3 m;
  q.ToRotationMatrix(m);
  Ogre::Radian yaw, pitch, roll;
  m.ToEulerAnglesYXZ(yaw, pitch, roll);
  Ogre::Matrix3 rebuilt;
  rebuilt.FromEulerAnglesYXZ(yaw, pitch, roll);
  return Ogre::Quaternion(rebuilt);
}

}  // namespace

// ToAngleAxis takes the angle as 2 acos(w): a turn of 2.89e-4 rad about x
// (the checker's quat_log sample 85, taken the short way as the glue does)
// has w = 0.99999999, which is 1 in float, and comes back as angle 0,
// although x = 1.44e-4 carries it to float accuracy. Any turn below about
// 4.9e-4 rad (where 1 - w reaches half a float ulp) is lost so.
TEST(OgreToAngleAxis, SmallRotationComesBackAsNoRotation) {
  const Ogre::Quaternion q(0.9999999895751788f, -0.0001443940519882203f, 0, 0);
  constexpr float kTrueAngle = 2.887881049797869e-4f;  // 2 atan2(|x|, w)
  Ogre::Radian angle;
  Ogre::Vector3 axis;
  q.ToAngleAxis(angle, axis);
  EXPECT_EQ(q.w, 1.0f);
  EXPECT_EQ(angle.valueRadians(), 0.0f);
  EXPECT_GT(kTrueAngle - angle.valueRadians(), 1000 * kSingleTolerance * kTrueAngle);
}

// Its twin in float: atan2 of the same float quaternion keeps the angle.
TEST(OgreToAngleAxis, SmallRotationIsWithinFloatsReach) {
  const Ogre::Quaternion q(0.9999999895751788f, -0.0001443940519882203f, 0, 0);
  constexpr float kTrueAngle = 2.887881049797869e-4f;
  const float angle = 2 * std::atan2(std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z), q.w);
  EXPECT_NEAR(angle, kTrueAngle, kSingleTolerance * kTrueAngle);
}

// The other side of acos near 1: w one float ulp below 1 (a turn of 2e-8
// rad, unit to float rounding) comes back as 6.9e-4 rad, acos(1 - 2^-24)
// doubled. The checker saw it on angular_distance (1e-8 rad apart read as
// 9.8e-4, two ulps) and sub_quat.
TEST(OgreToAngleAxis, NearIdentityComesBackAsAcosOfOneUlp) {
  const Ogre::Quaternion q(1.0f - 5.9604645e-8f, 1e-8f, 0, 0);
  constexpr float kOgreAngle = 6.90533954e-4f;
  constexpr float kTrueAngle = 2e-8f;  // 2 atan2(|x|, w)
  Ogre::Radian angle;
  Ogre::Vector3 axis;
  q.ToAngleAxis(angle, axis);
  EXPECT_NEAR(angle.valueRadians(), kOgreAngle, kRecordTolerance * kOgreAngle);
  EXPECT_GT(angle.valueRadians() - kTrueAngle, 100 * kSingleTolerance);
}

// getRotationTo answers a half turn about an axis of its choice once
// b = |a| + a . dest is below 1e-6 |a|, i.e. within about 1.4e-3 rad of
// antiparallel. For v 1e-3 rad from -z (float keeps that: v.z is
// -0.99999952) OGRE answers [0, 0, -1, 0], which turns +z onto -z, 1e-3
// from v; the shortest arc is w = sin(5e-4). The checker's witness (its
// sample 1405, v 8.6e-5 rad from -z) answers the same.
TEST(OgreGetRotationTo, NearAntiparallelAnswersAHalfTurn) {
  const double off = 1e-3;
  const Ogre::Vector3 v(float(std::sin(off)), 0, float(-std::cos(off)));
  const Ogre::Quaternion q = Ogre::Vector3::UNIT_Z.getRotationTo(v);
  EXPECT_EQ(q.w, 0.0f);  // OGRE's answer: [w, x, y, z] = [0, 0, -1, 0]
  EXPECT_NEAR(q.y, -1.0f, kRecordTolerance);
  const Ogre::Vector3 turned = q * Ogre::Vector3::UNIT_Z;  // the true answer turns +z onto v
  EXPECT_GT((turned - v).length(), 100 * kSingleTolerance);
  EXPECT_GT(std::fabs(float(std::sin(off / 2)) - std::fabs(q.w)), 100 * kSingleTolerance);
}

// The other end, which the checker's tiny-angle family draws: RealEqual(b, 2 |a|), to
// float epsilon, answers the identity for v within about 4.9e-4 rad of +z;
// for v 3e-4 rad from +z the shortest arc has x = sin(1.5e-4).
TEST(OgreGetRotationTo, NearParallelAnswersTheIdentity) {
  const double off = 3e-4;
  const Ogre::Vector3 v(float(std::sin(off)), 0, float(std::cos(off)));
  const Ogre::Quaternion q = Ogre::Vector3::UNIT_Z.getRotationTo(v);
  EXPECT_EQ(q, Ogre::Quaternion::IDENTITY);
  const Ogre::Vector3 turned = q * Ogre::Vector3::UNIT_Z;
  EXPECT_GT((turned - v).length(), 100 * kSingleTolerance);
}

// Its twin in float: the shortest arc from the angle atan2(|z x v|, z . v)
// and the axis z x v turns +z onto the same float v to float accuracy.
TEST(OgreGetRotationTo, NearAntiparallelIsWithinFloatsReach) {
  const double off = 1e-3;
  const Ogre::Vector3 v(float(std::sin(off)), 0, float(-std::cos(off)));
  const Ogre::Vector3 cross = Ogre::Vector3::UNIT_Z.crossProduct(v);
  const float angle = std::atan2(cross.length(), Ogre::Vector3::UNIT_Z.dotProduct(v));
  const Ogre::Quaternion q(Ogre::Radian(angle), cross.normalisedCopy());
  EXPECT_LT(((q * Ogre::Vector3::UNIT_Z) - v).length(), 10 * kSingleTolerance);
}

// At gimbal lock (pitch exactly +-pi/2) ToEulerAnglesYXZ takes its "not
// unique" branch and answers the yaw with the wrong sign: yaw 0.5, pitch
// pi/2, roll 0 comes back as yaw -0.5, pitch pi/2, roll 0, which rebuilds
// a rotation 0.96 away (element of the matrix). At the lock the matrix's
// first row is (cos(yaw - roll), sin(yaw - roll), 0), so atan2(-m01, m00),
// which OGRE takes for yaw + roll (or yaw - roll), is roll - yaw. The
// checker's witness (its gimbal-lock sample 2439) rebuilds 0.999 away.
TEST(OgreToEulerAnglesYXZ, GimbalLockNegatesTheYaw) {
  for (const float pitch : {Ogre::Math::HALF_PI, -Ogre::Math::HALF_PI}) {
    Ogre::Matrix3 m;
    m.FromEulerAnglesYXZ(Ogre::Radian(0.5f), Ogre::Radian(pitch), Ogre::Radian(0.0f));
    Ogre::Radian yaw, got_pitch, roll;
    EXPECT_FALSE(m.ToEulerAnglesYXZ(yaw, got_pitch, roll));  // "not a unique solution"
    EXPECT_NEAR(yaw.valueRadians(), -0.5f, kRecordTolerance);  // the true yaw is 0.5
    EXPECT_EQ(roll.valueRadians(), 0.0f);
    const Ogre::Quaternion q(m);
    EXPECT_GT(quaternion_difference(rebuilt_from_yxz(q), q), 0.1f);
  }
  const Ogre::Quaternion witness(0.4996081515798068f, 0.49960814653842867f, -0.5003915447890961f,
                                 0.5003915433848046f);
  EXPECT_GT(quaternion_difference(rebuilt_from_yxz(witness), witness), 0.99f);
}

// Near the lock, short of the branch, yaw and roll are atan2 of matrix
// elements that are float rounding noise: for a half turn about
// (0, 1, -1) / sqrt 2 (pitch 1.4e-9 short of pi/2; the checker's near_pi
// sample 237) OGRE answers yaw 0.0119, pitch 1.57045, roll -0.0119, which
// rebuild a rotation 0.707 away; the true yaw - roll is pi. The checker's
// single-precision bound (1e-2, asin's half of float's digits with room) is
// met by any extraction that takes the lock branch below that reach.
TEST(OgreToEulerAnglesYXZ, NearGimbalLockAnglesAreRoundingNoise) {
  const Ogre::Quaternion q(4.999999801378456e-10f, 0.0f, 0.7071067811865475f, -0.7071067811865475f);
  Ogre::Matrix3 m;
  q.ToRotationMatrix(m);
  Ogre::Radian yaw, pitch, roll;
  EXPECT_TRUE(m.ToEulerAnglesYXZ(yaw, pitch, roll));
  EXPECT_NEAR(yaw.valueRadians(), 0.011862726f, kRecordTolerance);
  EXPECT_NEAR(roll.valueRadians(), -0.011862726f, kRecordTolerance);
  EXPECT_GT(quaternion_difference(rebuilt_from_yxz(q), q), 0.7f);
}
