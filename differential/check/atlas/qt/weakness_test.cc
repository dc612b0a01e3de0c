// Qt 5's QQuaternion weaknesses that transforms_check found through the
// atlas adapter (adapter.cc), confirmed here on the library alone: beyond the
// single precision of every QQuaternion (expected, and the checker's
// precision finding), getAxisAndAngle loses small rotations entirely,
// rotationTo answers a half turn near antiparallel, and toEulerAngles does
// not rebuild the rotation at and near gimbal lock. Each test pins the
// library's current answer: it passes while the weakness is there; where
// the loss could be mistaken for float's own, a twin computes the answer in
// float another way and gets it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <QtGui/QQuaternion>
#include <QtGui/QVector3D>
#include <QtGui/QVector4D>

namespace {

// The relative rounding of a float answer, with room for a few operations.
constexpr float kSingleTolerance = 1e-6f;
// Qt's answer as recorded; the last float bits may move with libm.
constexpr float kRecordTolerance = 1e-5f;

float angle_in_radians(const QQuaternion& q) {
  QVector3D axis;
  float degrees = -1;
  q.getAxisAndAngle(&axis, &degrees);
  return float(degrees * M_PI / 180);
}

// A turn of 5e-3 rad about +x comes back as angle 0 (and a zero axis): well
// above float rounding, the whole rotation is lost. Measured threshold: about
// 6.3e-3 rad, where sin(angle / 2)^2 reaches 1e-5, Qt's fuzzy zero for
// floats.
TEST(QtGetAxisAndAngle, SmallRotationComesBackAsNoRotation) {
  const double angle = 5e-3;
  const QQuaternion q(float(std::cos(angle / 2)), float(std::sin(angle / 2)), 0, 0);
  EXPECT_EQ(angle_in_radians(q), 0.0f);
  EXPECT_GT(angle - angle_in_radians(q), 1000 * kSingleTolerance * angle);
}

// Its twin just above the threshold: 1e-2 rad comes back to float accuracy
// (acos near 1 costs a few digits), so the loss above is the threshold's.
TEST(QtGetAxisAndAngle, RotationAboveTheThresholdComesBack) {
  const double angle = 1e-2;
  const QQuaternion q(float(std::cos(angle / 2)), float(std::sin(angle / 2)), 0, 0);
  EXPECT_NEAR(angle_in_radians(q), angle, 1e-3 * angle);
}

// The largest component difference of two rotations, up to the sign.
float quaternion_difference(const QQuaternion& a, const QQuaternion& b) {
  const QVector4D same = a.toVector4D() - b.toVector4D(), opposite = a.toVector4D() + b.toVector4D();
  float s = 0, o = 0;
  for (int i = 0; i < 4; ++i) s = std::max(s, std::fabs(same[i])), o = std::max(o, std::fabs(opposite[i]));
  return std::min(s, o);
}

// The rotation that toEulerAngles' angles (pitch, yaw, roll, in degrees) rebuild.
QQuaternion rebuilt_from_euler(const QQuaternion& q) {
  const QVector3D angles = q.toEulerAngles();
  return QQuaternion::fromEulerAngles(angles);
}

}  // namespace

// rotationTo answers a half turn about an axis of its choice once
// qFuzzyIsNull(1 + from . to), |1 + d| <= 1e-5, i.e. within about 4.47e-3
// rad of antiparallel (measured: 4.4e-3 gives the half turn, 4.5e-3 the
// shortest arc): for v 3e-3 rad from -z Qt answers [0, 0, -1, 0], which
// turns +z onto -z, 3e-3 from v; the shortest arc has w = sin(1.5e-3). The
// checker's witness (its sample 1706, v 3.3e-3 rad from -z) answers the same.
TEST(QtRotationTo, NearAntiparallelAnswersAHalfTurn) {
  const double off = 3e-3;
  const QVector3D v(float(std::sin(off)), 0, float(-std::cos(off)));
  const QQuaternion q = QQuaternion::rotationTo(QVector3D(0, 0, 1), v);
  EXPECT_EQ(q.scalar(), 0.0f);  // Qt's answer: [w, x, y, z] = [0, 0, -1, 0]
  EXPECT_NEAR(q.y(), -1.0f, kRecordTolerance);
  const QVector3D turned = q.rotatedVector(QVector3D(0, 0, 1));  // the true answer turns +z onto v
  EXPECT_GT((turned - v).length(), 1000 * kSingleTolerance);
}

// Its twin in float: the shortest arc from the angle atan2(|z x v|, z . v)
// and the axis z x v turns +z onto the same float v to float accuracy.
TEST(QtRotationTo, NearAntiparallelIsWithinFloatsReach) {
  const double off = 3e-3;
  const QVector3D z(0, 0, 1), v(float(std::sin(off)), 0, float(-std::cos(off)));
  const QVector3D cross = QVector3D::crossProduct(z, v);
  const float degrees = float(std::atan2(cross.length(), QVector3D::dotProduct(z, v)) * 180 / M_PI);
  const QQuaternion q = QQuaternion::fromAxisAndAngle(cross.normalized(), degrees);
  EXPECT_LT((q.rotatedVector(z) - v).length(), 10 * kSingleTolerance);
}

// At gimbal lock (-2 (yz - wx) exactly 1, pitch 90 degrees) toEulerAngles
// takes its "not unique" branch and answers the yaw with the wrong sign:
// q = [0.5, 0.5, -0.5, 0.5] is pitch 90, yaw -90, roll 0
// (fromEulerAngles(90, -90, 0) gives it), and Qt answers pitch 90, yaw 90,
// roll 0, which rebuild [0.5, 0.5, 0.5, -0.5], 1 away. The checker's
// witness (its gimbal-lock sample 2439) rebuilds 0.999 away.
TEST(QtToEulerAngles, GimbalLockAnswersTheYawWithTheWrongSign) {
  const QQuaternion q(0.5f, 0.5f, -0.5f, 0.5f);
  EXPECT_LT(quaternion_difference(QQuaternion::fromEulerAngles(90, -90, 0), q), kSingleTolerance);
  const QVector3D angles = q.toEulerAngles();  // (pitch, yaw, roll)
  EXPECT_NEAR(angles.x(), 90.0f, kRecordTolerance);
  EXPECT_NEAR(angles.y(), 90.0f, kRecordTolerance);  // the true yaw is -90
  EXPECT_EQ(angles.z(), 0.0f);
  EXPECT_GT(quaternion_difference(rebuilt_from_euler(q), q), 0.99f);
}

// Near the lock, short of the branch, yaw and roll are atan2 of numbers
// that are float rounding noise: fromEulerAngles(90, 30, 0) rounds to a
// float quaternion whose -2 (yz - wx) is just below 1, and Qt answers
// pitch 89.972, yaw 0, roll 0, which rebuild a rotation 0.18 away (the
// checker's near_pi sample 237, a half turn 1.4e-9 from the lock, 0.707
// away). The checker's single-precision bound (1e-2, asin's half of float's
// digits with room) is met by any extraction that takes the lock branch
// below that reach.
TEST(QtToEulerAngles, NearGimbalLockAnglesAreRoundingNoise) {
  const QQuaternion q = QQuaternion::fromEulerAngles(90, 30, 0);
  const QVector3D angles = q.toEulerAngles();
  EXPECT_NEAR(angles.x(), 89.9720306f, kRecordTolerance);
  EXPECT_EQ(angles.y(), 0.0f);  // the true yaw is 30 (with roll 0)
  EXPECT_GT(quaternion_difference(rebuilt_from_euler(q), q), 0.1f);
  const QQuaternion witness(4.999999801378456e-10f, 0.0f, 0.7071067811865475f, -0.7071067811865475f);
  EXPECT_GT(quaternion_difference(rebuilt_from_euler(witness), witness), 0.7f);
}
