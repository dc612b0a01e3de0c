// Orocos KDL 1.5's weaknesses that transforms_check found through the atlas
// adapter, confirmed here by calling KDL directly: each test states the
// input, KDL's answer (measured on Debian 12, amd64) and the true one, and
// passes while KDL still answers so. One test per weakness (and a twin
// where it shows that double can do better).
#include <kdl/frames.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

// transforms_check's kAbsoluteTolerance: an answer further than this from
// the true one fails there.
constexpr double kCheckerTolerance = 1e-12;
// KDL's answer as recorded; its last bits may move with libm, its leading
// nine digits (what the witness is about) do not.
constexpr double kRecordTolerance = 1e-9;

// KDL takes quaternions (x, y, z, w); the witnesses are written [w, x, y, z].
KDL::Rotation from_wxyz(double w, double x, double y, double z) { return KDL::Rotation::Quaternion(x, y, z, w); }
// |v| without KDL's Norm, whose 1e-6 cut is part of what is tested.
double length(const KDL::Vector& v) { return std::sqrt(dot(v, v)); }

}  // namespace

// GetQuaternion's documentation promises "the norm of (x,y,z,w) is 1"; for a
// matrix that drifted by 1e-6 from a rotation it is 1.4e-7 short (the
// checker's fixed drifted case).
TEST(KdlGetQuaternion, DriftedMatrixGivesNonUnitQuaternion) {
  const KDL::Rotation drifted(0.9999993343381361, 5.879376894299417e-07, -9.158622477475999e-07,
                              -2.5428216901361077e-07, 0.9999993547389274, 5.477269135169069e-07,
                              -4.087258264769566e-07, 2.598683089973881e-07, 1.0000001906446094);
  double x, y, z, w;
  drifted.GetQuaternion(x, y, z, w);
  const double kdl_norm = std::sqrt(w * w + x * x + y * y + z * z);
  constexpr double kKdlNorm = 0.9999998599651994;
  constexpr double kTrueNorm = 1.0;
  EXPECT_NEAR(kdl_norm, kKdlNorm, kRecordTolerance);
  EXPECT_GT(std::fabs(kdl_norm - kTrueNorm), kCheckerTolerance);
}

// GetRot (the rotation vector) answers zero for a rotation by 2.03e-8 rad:
// its angle comes from the trace, where such a turn is below rounding.
TEST(KdlGetRot, TinyRotationBecomesZero) {
  const KDL::Rotation r = from_wxyz(-1.0, -1.0125742041488484e-08, 0.0, 0.0);
  const KDL::Vector kdl_answer = r.GetRot();
  const KDL::Vector true_answer(2.0251484045274992e-08, 0.0, 0.0);  // 2 asin(|v|) along v of -q
  EXPECT_NEAR(length(kdl_answer), 0.0, kRecordTolerance);
  EXPECT_GT(length(kdl_answer - true_answer), kCheckerTolerance);
}

// GetRot near a half turn: for a rotation 5.5e-7 rad short of pi the axis is
// taken from the diagonal, which loses half the digits (error 5.5e-7).
TEST(KdlGetRot, NearHalfTurnLosesPrecision) {
  const double w = 2.7697116606345549e-07, x = 0.90235500906790156, y = 0.42413535241272904,
               z = 0.076580940472943809;
  const KDL::Vector kdl_answer = from_wxyz(w, x, y, z).GetRot();
  const double s = std::sqrt(x * x + y * y + z * z);
  const double angle = 2.0 * std::atan2(s, w);  // the true answer: angle * axis, the short way
  const KDL::Vector true_answer(angle * x / s, angle * y / s, angle * z / s);
  constexpr double kKdlError = 5.5394230441112728e-07;
  EXPECT_NEAR(length(kdl_answer - true_answer), kKdlError, kRecordTolerance);
  EXPECT_GT(length(kdl_answer - true_answer), kCheckerTolerance);
}

// GetRotAngle answers 0 for two orientations 2.0e-8 rad apart (acos of the
// trace, which rounds to 3), the checker's tiny-angle sample.
TEST(KdlGetRotAngle, TinyAngleBecomesZero) {
  const KDL::Rotation a = from_wxyz(-0.08353484135225202, 0.31248094902976287, -0.7465153431867255, -0.5814571602108949);
  const KDL::Rotation b = from_wxyz(-0.08353483196206839, 0.31248094786262526, -0.74651534598698, -0.5814571585920014);
  KDL::Vector axis;
  const double kdl_angle = (a.Inverse() * b).GetRotAngle(axis);
  constexpr double kTrueAngle = 2.0000000047021843e-08;  // 2 atan2(|v|, |w|) of a* b
  EXPECT_NEAR(kdl_angle, 0.0, kRecordTolerance);
  EXPECT_GT(std::fabs(kdl_angle - kTrueAngle), kCheckerTolerance);
}

// Vector::Normalize refuses (answers norm 0 and (1, 0, 0)) any vector shorter
// than KDL::epsilon, 1e-6 by default, as its documentation says; a short but
// nonzero vector has a direction. (Normalize(0.0) does not help: Norm() keeps
// its own 1e-6 cut, so it divides by zero and answers infinities.)
TEST(KdlNormalize, RefusesShortVectors) {
  KDL::Vector v(0.0, 5.0e-7, 0.0);
  const double kdl_norm = v.Normalize();
  EXPECT_EQ(kdl_norm, 0.0);
  EXPECT_EQ(v, KDL::Vector(1.0, 0.0, 0.0));  // KDL's answer
  const KDL::Vector true_direction(0.0, 1.0, 0.0);
  EXPECT_GT(length(v - true_direction), kCheckerTolerance);
}

namespace {

// The largest component difference of two rotations, up to the sign.
double quaternion_difference(const KDL::Rotation& a, const double q_wxyz[4]) {
  double x, y, z, w;
  a.GetQuaternion(x, y, z, w);
  const double got[4] = {w, x, y, z};
  double same = 0, opposite = 0;
  for (int i = 0; i < 4; ++i) {
    same = std::max(same, std::fabs(got[i] - q_wxyz[i]));
    opposite = std::max(opposite, std::fabs(got[i] + q_wxyz[i]));
  }
  return std::min(same, opposite);
}

// transforms_check's bound on an Euler rebuild in double (kEulerRebuildDouble
// in src/probes.cc): asin keeps half the digits near gimbal lock, sqrt(eps)
// = 1.5e-8, with room for the extraction's conditioning.
constexpr double kEulerRebuildTolerance = 1e-6;

}  // namespace

// GetRPY takes its gimbal-lock branch only within 1e-12 of pitch +-pi/2;
// just outside it, roll = atan2(r21, r22) and yaw = atan2(r10, r00) are
// ratios of elements of size cos(pitch) ~ 1e-12 that carry 1e-16 of
// rounding each, so the angles are good to about 1e-4 and rebuild the
// rotation only to 1.9e-5 (the checker's gimbal-lock sample 2170, pitch
// 1.1e-12 short of pi/2). A cut at sqrt(eps) ~ 1e-8 would cost at most that
// much: the twin below is KDL's own lock branch on the same matrix.
TEST(KdlGetRPY, JustOutsideTheGimbalLockCutLosesDigits) {
  const double q[4] = {0.3716517254069768, -0.601560466621198, 0.3716517254076219, 0.6015604666216368};
  const KDL::Rotation r = from_wxyz(q[0], q[1], q[2], q[3]);
  double roll, pitch, yaw;
  r.GetRPY(roll, pitch, yaw);
  EXPECT_NEAR(M_PI / 2 - pitch, 1.1e-12, 1e-13);  // outside the 1e-12 cut
  EXPECT_NEAR(roll, 1.5270110643857271, kRecordTolerance);  // KDL's answer
  EXPECT_NEAR(yaw, -2.7214731485108321, kRecordTolerance);
  constexpr double kKdlRebuildError = 1.8965e-05;
  EXPECT_NEAR(quaternion_difference(KDL::Rotation::RPY(roll, pitch, yaw), q), kKdlRebuildError, 1e-8);
  EXPECT_GT(quaternion_difference(KDL::Rotation::RPY(roll, pitch, yaw), q), kEulerRebuildTolerance);
}

// Its twin: KDL's lock branch (roll 0, yaw = atan2(-r01, r11)) on the same
// matrix rebuilds it to 5e-13, so double can do it here.
TEST(KdlGetRPY, TheLockBranchWouldRebuildIt) {
  const double q[4] = {0.3716517254069768, -0.601560466621198, 0.3716517254076219, 0.6015604666216368};
  const KDL::Rotation r = from_wxyz(q[0], q[1], q[2], q[3]);
  double roll, pitch, yaw;
  r.GetRPY(roll, pitch, yaw);
  const double lock_yaw = std::atan2(-r.data[1], r.data[4]);
  EXPECT_LT(quaternion_difference(KDL::Rotation::RPY(0.0, pitch, lock_yaw), q), 1e-11);
}
