// ODE 0.16's weaknesses that transforms_check found through the atlas
// adapter, confirmed here by calling ODE directly: each test states the
// input, ODE's answer (measured on Debian 12, amd64, dReal double) and the
// true one, and passes while ODE still answers so. One test per weakness.
#include <ode/odemath.h>
#include <ode/rotation.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

// transforms_check's kAbsoluteTolerance: an answer further than this from
// the true one fails there.
constexpr double kCheckerTolerance = 1e-12;
// ODE's answer as recorded; its last bits may move with libm, its leading
// nine digits (what the witness is about) do not.
constexpr double kRecordTolerance = 1e-9;

}  // namespace

// dQfromR does not normalise: a matrix that drifted by 1e-6 from a rotation
// gives a quaternion 1.4e-7 short of unit (the checker's fixed drifted case).
TEST(OdeDQfromR, DriftedMatrixGivesNonUnitQuaternion) {
  // A dMatrix3 is three rows of four (the fourth is padding).
  const dMatrix3 drifted = {0.9999993343381361,     5.879376894299417e-07, -9.158622477475999e-07, 0,
                            -2.5428216901361077e-07, 0.9999993547389274,   5.477269135169069e-07,  0,
                            -4.087258264769566e-07,  2.598683089973881e-07, 1.0000001906446094,    0};
  dQuaternion q;
  dQfromR(q, drifted);
  const double ode_norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  constexpr double kOdeNorm = 0.9999998599651994;
  constexpr double kTrueNorm = 1.0;
  EXPECT_NEAR(ode_norm, kOdeNorm, kRecordTolerance);
  EXPECT_GT(std::fabs(ode_norm - kTrueNorm), kCheckerTolerance);
}

// dSafeNormalize3 answers 1 ("normalised") for a vector with a NaN
// component and writes NaNs: it refuses only a zero vector. The true
// answer: refuse it (0), as the ABI's normalize3_checked must.
TEST(OdeDSafeNormalize3, AcceptsNaN) {
  dVector3 v = {-1.851751975715923, std::numeric_limits<double>::quiet_NaN(), -2.9667412807929914, 0};
  const int ode_status = dSafeNormalize3(v);
  constexpr int kOdeStatus = 1;   // "normalised"
  constexpr int kTrueStatus = 0;  // refused
  EXPECT_EQ(ode_status, kOdeStatus);
  EXPECT_NE(ode_status, kTrueStatus);
  EXPECT_TRUE(std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2]));
}
