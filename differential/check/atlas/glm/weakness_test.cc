// glm 0.9.9's weaknesses that transforms_check found through the atlas
// adapter, confirmed here by calling glm directly: each test states the
// input, glm's answer (measured on Debian 12, amd64) and the true one, and
// passes while glm still answers so. One test per weakness.
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

// transforms_check's kAbsoluteTolerance: an answer further than this from
// the true one fails there.
constexpr double kCheckerTolerance = 1e-12;
// glm's answer as recorded; its last bits may move with libm, its leading
// nine digits (what the witness is about) do not.
constexpr double kRecordTolerance = 1e-9;

glm::dmat3 from_rows(const double (&m)[9]) {
  // glm is column-major: m[column][row].
  return glm::dmat3(m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]);
}

}  // namespace

// quat_cast does not normalise: a matrix that drifted by 1e-6 from a rotation
// gives a quaternion 1.4e-7 short of unit (the checker's fixed drifted case).
TEST(GlmQuatCast, DriftedMatrixGivesNonUnitQuaternion) {
  const double drifted[9] = {0.9999993343381361,    5.879376894299417e-07, -9.158622477475999e-07,
                             -2.5428216901361077e-07, 0.9999993547389274,  5.477269135169069e-07,
                             -4.087258264769566e-07, 2.598683089973881e-07, 1.0000001906446094};
  const double glm_norm = glm::length(glm::quat_cast(from_rows(drifted)));
  constexpr double kGlmNorm = 0.9999998599651994;
  constexpr double kTrueNorm = 1.0;
  EXPECT_NEAR(glm_norm, kGlmNorm, kRecordTolerance);
  EXPECT_GT(std::fabs(glm_norm - kTrueNorm), kCheckerTolerance);
}

// rotation(+z, v) for v 1.1e-7 rad from -z: Melax's formula divides by
// sqrt(2 (1 + cos)), which has lost all but a digit to cancellation; the
// answer is not unit (1.0055) and turns +z 0.02 away from v.
TEST(GlmRotation, NearAntipodalLosesPrecision) {
  const glm::dvec3 v = glm::normalize(glm::dvec3(-5.3201196823867996e-05, -6.187962672269846e-07, -497.2589360382811));
  const glm::dquat q = glm::rotation(glm::dvec3(0.0, 0.0, 1.0), v);
  constexpr double kGlmNorm = 1.0054557918273406;
  constexpr double kTrueNorm = 1.0;
  EXPECT_NEAR(glm::length(q), kGlmNorm, kRecordTolerance);
  EXPECT_GT(std::fabs(glm::length(q) - kTrueNorm), kCheckerTolerance);
  const glm::dvec3 turned = q * glm::dvec3(0.0, 0.0, 1.0);  // the true answer turns +z onto v
  EXPECT_GT(glm::length(turned - v), 0.01);
}

// eulerAngles at gimbal lock: for the rotation glm builds from (0.3, pi/2,
// 0.7), yaw comes out 2e-8 short of pi/2 and pitch and roll from rounding
// noise, so the angles glm answers do not rebuild the rotation.
TEST(GlmEulerAngles, GimbalLockDoesNotRebuild) {
  const glm::dquat q(glm::dvec3(0.3, glm::half_pi<double>(), 0.7));
  const glm::dvec3 angles = glm::eulerAngles(q);
  const glm::dvec3 kGlmAngles(-0.39999999999999986, 1.5707963057214724, 0.5880026035475675);
  EXPECT_NEAR(angles.x, kGlmAngles.x, kRecordTolerance);
  EXPECT_NEAR(angles.y, kGlmAngles.y, kRecordTolerance);
  EXPECT_NEAR(angles.z, kGlmAngles.z, kRecordTolerance);
  // The true answer is any angles that rebuild q (up to sign), e.g. (0.3,
  // pi/2, 0.7) itself; glm's are 0.29 from q (|q - rebuilt|).
  const glm::dquat rebuilt(angles);
  const double distance = std::fmin(glm::length(q - rebuilt), glm::length(q + rebuilt));
  EXPECT_GT(distance, kCheckerTolerance);
}
