// assimp 5.2's math weaknesses (in its double templates) that
// transforms_check found through the atlas adapter, confirmed here by
// calling assimp directly: each test states the input, assimp's answer
// (measured on Debian 12, amd64) and the true one, and passes while assimp
// still answers so. One test per weakness.
#include <assimp/matrix3x3.h>
#include <assimp/matrix4x4.h>
#include <assimp/quaternion.h>
#include <assimp/vector3.h>
// The template definitions; vector3.inl first, the others use its operators.
#include <assimp/vector3.inl>
#include <assimp/quaternion.inl>
#include <assimp/matrix3x3.inl>
#include <assimp/matrix4x4.inl>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using Quat = aiQuaterniont<double>;
using Vec = aiVector3t<double>;
using Mat3 = aiMatrix3x3t<double>;
using Mat4 = aiMatrix4x4t<double>;

// transforms_check's kAbsoluteTolerance: an answer further than this from
// the true one fails there.
constexpr double kCheckerTolerance = 1e-12;
// assimp's answer as recorded; its last bits may move with libm, its leading
// nine digits (what the witness is about) do not.
constexpr double kRecordTolerance = 1e-9;

double norm(const Quat& q) { return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z); }

}  // namespace

// aiQuaterniont(aiMatrix3x3t) does not normalise: a matrix that drifted by
// 1e-6 from a rotation gives a quaternion 1.4e-7 short of unit (the
// checker's fixed drifted case).
TEST(AssimpQuaternionFromMatrix, DriftedMatrixGivesNonUnitQuaternion) {
  const Mat3 drifted(0.9999993343381361, 5.879376894299417e-07, -9.158622477475999e-07, -2.5428216901361077e-07,
                     0.9999993547389274, 5.477269135169069e-07, -4.087258264769566e-07, 2.598683089973881e-07,
                     1.0000001906446094);
  const double assimp_norm = norm(Quat(drifted));
  constexpr double kAssimpNorm = 0.9999998599651994;
  constexpr double kTrueNorm = 1.0;
  EXPECT_NEAR(assimp_norm, kAssimpNorm, kRecordTolerance);
  EXPECT_GT(std::fabs(assimp_norm - kTrueNorm), kCheckerTolerance);
}

// FromToMatrix computes with aiVector3D (float) temporaries even in
// aiMatrix3x3t<double>: the matrix turning +z onto (0.6, 0.8, 0) turns it
// onto (0.60000002384185791, 0.80000001192092896, 0), float's rounding.
TEST(AssimpFromToMatrix, DoubleTemplateRoundsToFloat) {
  const Vec to(0.6, 0.8, 0.0);
  Mat3 m;
  Mat3::FromToMatrix(Vec(0, 0, 1), to, m);
  const Vec turned = m * Vec(0, 0, 1);
  EXPECT_NEAR(turned.x, 0.60000002384185791, kRecordTolerance);  // assimp's answer
  EXPECT_NEAR(turned.y, 0.80000001192092896, kRecordTolerance);
  EXPECT_GT((turned - to).Length(), kCheckerTolerance);  // the true answer turns +z onto `to`
}

namespace {

// The shortest arc taking +z onto the unit vector `to`: the turn by the angle
// between them about z x to (the ABI's quat_z_to_vec, mju_quatZ2Vec).
Quat shortest_arc_from_z(const Vec& to) {
  Vec axis(-to.y, to.x, 0.0);  // z x to
  const double angle = std::atan2(axis.Length(), to.z);
  axis.Normalize();
  return Quat(axis, angle);
}

// The largest component difference of two rotations, up to the sign.
double quaternion_difference(const Quat& a, const Quat& b) {
  const double same = std::max({std::fabs(a.w - b.w), std::fabs(a.x - b.x), std::fabs(a.y - b.y), std::fabs(a.z - b.z)});
  const double opposite = std::max({std::fabs(a.w + b.w), std::fabs(a.x + b.x), std::fabs(a.y + b.y), std::fabs(a.z + b.z)});
  return std::min(same, opposite);
}

}  // namespace

// Within |from . to| > 1 - 1e-5 of parallel or antiparallel (about 4.5e-3
// rad) FromToMatrix builds its matrix from two reflections (Moeller and
// Hughes's "almost parallel" case): it turns +z onto `to`, but it is not
// the shortest arc. For `to` 6.5e-6 rad from -z (the checker's sample 1065)
// it answers a half turn about x, [0, 1, 3.2e-6, 3.2e-6], where the
// shortest arc is (nearly) a half turn about y: the two differ by a half
// turn about z.
TEST(AssimpFromToMatrix, NearAntiparallelIsNotTheShortestArc) {
  Vec to(2507719.405334518, 1.3592326350659578, -388178036150.4531);
  to.Normalize();
  Mat3 m;
  Mat3::FromToMatrix(Vec(0, 0, 1), to, m);
  const Quat q(m);
  EXPECT_NEAR(q.x, 0.99999999999478317, kRecordTolerance);  // assimp's answer
  EXPECT_NEAR(q.y, 3.2301149986037924e-06, kRecordTolerance);
  EXPECT_LT((m * Vec(0, 0, 1) - to).Length(), 1e-6);  // it does turn +z onto `to` (to float rounding)
  EXPECT_GT(quaternion_difference(q, shortest_arc_from_z(to)), 0.99);
}

// Near parallel the same branch adds a twist about `to` of about the angle
// itself: for `to` 1e-3 rad from +z (about y) assimp answers z = 5e-4,
// where the shortest arc has none.
TEST(AssimpFromToMatrix, NearParallelAddsATwist) {
  const double off = 1e-3;
  const Vec to(std::sin(off), 0.0, std::cos(off));
  Mat3 m;
  Mat3::FromToMatrix(Vec(0, 0, 1), to, m);
  const Quat q(m);
  EXPECT_NEAR(q.z, 4.9999991e-4, 1e-6);  // assimp's answer (float temporaries)
  EXPECT_GT(quaternion_difference(q, shortest_arc_from_z(to)), 1e-4);
}

// Decompose(scaling, axis, angle, position) divides the vector part by
// sin(angle / 2) only when that is at least 10e-3f: for a turn by 0.01 rad
// about x its axis is (0.005, 0, 0), not a unit vector, so axis * angle is
// 200 times too short.
TEST(AssimpDecomposeAxisAngle, SmallAngleAxisNotNormalised) {
  const Quat q(Vec(1, 0, 0), 0.01);
  Vec scaling, axis, position;
  double angle = 0;
  Mat4(Vec(1, 1, 1), q, Vec(0, 0, 0)).Decompose(scaling, axis, angle, position);
  EXPECT_NEAR(angle, 0.01, kRecordTolerance);
  EXPECT_NEAR(axis.x, std::sin(0.005), kRecordTolerance);  // assimp's answer: (0.0049999792, 0, 0)
  const Vec true_axis(1, 0, 0);
  EXPECT_GT((axis - true_axis).Length(), kCheckerTolerance);
}

// Decompose's angle is 2 acos(w) of the quaternion it extracts from the
// matrix, whose sign that extraction picks: for a 3.0620 rad turn about -x it
// answers 3.2212 rad about +x, the long way (the rotation vector is 2 pi
// longer than the short way's, in the opposite direction).
TEST(AssimpDecomposeAxisAngle, NearHalfTurnTakesTheLongWay) {
  const Quat q(0.039760176718915768, -0.99920925153207052, 0, 0);
  Vec scaling, axis, position;
  double angle = 0;
  Mat4(Vec(1, 1, 1), q, Vec(0, 0, 0)).Decompose(scaling, axis, angle, position);
  const double true_angle = 2.0 * std::atan2(0.99920925153207052, 0.039760176718915768);  // about -x
  EXPECT_NEAR(angle, 2.0 * M_PI - true_angle, kRecordTolerance);  // assimp's answer
  EXPECT_NEAR(axis.x, 1.0, kRecordTolerance);
  const Vec true_vector(-true_angle, 0, 0);
  EXPECT_GT((axis * angle - true_vector).Length(), kCheckerTolerance);
}
