// The kinematics comparisons against MuJoCo (comparisons/mujoco_kinematics.cc),
// one test each, and the conventions and regressions they surfaced.
#include "comparisons.h"
#include "diff_test.h"
#include "transforms/transforms.h"
#include "transforms_diff/own_math.h"
#include "transforms_mujoco/mujoco_adapter.h"

namespace transforms::diff {
namespace {

namespace mj = transforms::mujoco;

class MujocoKinematics : public ::testing::TestWithParam<Comparison> {};

TEST_P(MujocoKinematics, AgreesWithinBound) { testing::expect_agreement(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Differential, MujocoKinematics,
                         ::testing::ValuesIn(mujoco_kinematics_comparisons()),
                         testing::ComparisonName());

double max_abs_difference(const Quaternion& a, const Quaternion& b) {
  return std::fmax(std::fmax(std::fabs(a.w - b.w), std::fabs(a.x - b.x)),
                   std::fmax(std::fabs(a.y - b.y), std::fabs(a.z - b.z)));
}

// A few ulps of a unit-scale product: mju_derivQuat and mju_mulQuat sum the
// same four products in different orders.
constexpr double kProductRounding = 1e-15;

// MuJoCo 2.2.2's mju_derivQuat is 1/2 (0, vel) q, the derivative for a velocity
// in the parent frame; our deriv_quat is 1/2 q (0, vel), for a local one. This
// pins both facts, so that a change on either side shows here first (and the
// adapter's note and deriv_quat_local change with it).
TEST(DerivQuat, MujocoTakesParentFrameVelocity) {
  // The two differ by u x vel (u = q's vector part): (0, 0.5, 0.5) here.
  const Quaternion q{0.5, 0.5, -0.5, 0.5};
  const Vec3 vel{1.0, 0.0, 0.0};
  const Quaternion left = mj::mul_quat(Quaternion{0.0, vel.x, vel.y, vel.z}, q);
  const Quaternion half_left{0.5 * left.w, 0.5 * left.x, 0.5 * left.y, 0.5 * left.z};
  EXPECT_LE(max_abs_difference(mj::deriv_quat(q, vel), half_left), kProductRounding);
  // And it is not ours: the two conventions differ by O(|vel|) here.
  EXPECT_GT(max_abs_difference(mj::deriv_quat(q, vel), deriv_quat(q, vel)), 0.4);
  // Crossed through the adapter, they agree.
  EXPECT_LE(max_abs_difference(mj::deriv_quat_local(q, vel), deriv_quat(q, vel)), kProductRounding);
}

// Regression (lib/src/kinematics.cc, 52b97fa): quat_integrate normalised q
// before the product; mju_quatIntegrate normalises after it, so a q shorter
// than mjMINVAL gives the identity there, whatever the velocity.
TEST(QuatIntegrate, BelowMinNormGivesIdentityLikeMujoco) {
  const Quaternion tiny{1e-20, 0.0, 0.0, 0.0};
  const Vec3 vel{1.0, 0.0, 0.0};
  EXPECT_EQ(mj::quat_integrate(tiny, vel, 1.0), Quaternion::identity());
  EXPECT_EQ(quat_integrate(tiny, vel, 1.0), Quaternion::identity());
}

}  // namespace
}  // namespace transforms::diff
