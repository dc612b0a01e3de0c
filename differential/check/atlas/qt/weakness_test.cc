// Qt 5's QQuaternion weakness that transforms_check found through the atlas
// adapter (adapter.cc), confirmed here on the library alone: beyond the
// single precision of every QQuaternion (expected, and the checker's
// precision finding), getAxisAndAngle loses small rotations entirely. The
// test pins the library's current answer: it passes while the weakness is
// there.
#include <gtest/gtest.h>

#include <cmath>

#include <QtGui/QQuaternion>
#include <QtGui/QVector3D>

namespace {

// The relative rounding of a float answer, with room for a few operations.
constexpr float kSingleTolerance = 1e-6f;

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

}  // namespace
