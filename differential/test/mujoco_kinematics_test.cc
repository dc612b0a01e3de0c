// The kinematics comparisons against MuJoCo (comparisons/mujoco_kinematics.cc),
// one test each, and the conventions and regressions they surfaced.
#include "comparisons.h"
#include "diff_test.h"
#include "transforms/transforms.h"
#include "transforms_diff/own_math.h"
#include "transforms_mujoco/mujoco_adapter.h"

TRANSFORMS_DIFFERENTIAL_SUITE(MujocoKinematics, mujoco_kinematics_comparisons);

namespace transforms::diff {
namespace {

namespace mj = transforms::mujoco;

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
// checks: kin.deriv_quat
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
// checks: kin.integrate_normalizes
TEST(QuatIntegrate, BelowMinNormGivesIdentityLikeMujoco) {
  const Quaternion tiny{1e-20, 0.0, 0.0, 0.0};
  const Vec3 vel{1.0, 0.0, 0.0};
  EXPECT_EQ(mj::quat_integrate(tiny, vel, 1.0), Quaternion::identity());
  EXPECT_EQ(quat_integrate(tiny, vel, 1.0), Quaternion::identity());
}

// TinyAxisRegion: where we differ from MuJoCo on purpose (see
// comparisons/mujoco_kinematics.cc). For a nonzero axis vector shorter than
// mjMINVAL (1e-15), mju_quat2Vel, mju_subQuat and mju_quatIntegrate turn about
// +x; ours turn about v / |v| (kinematics.h). Ours is checked against that
// documented answer (own arithmetic), and MuJoCo's +x is pinned, so a change
// on either side shows here.

// A result of size s computed by a handful of roundings is within this
// many ulps of it, relative: atan2, one division, one product.
constexpr double kFewUlps = 8 * 2.220446049250313e-16;

void expect_relatively_near(const Vec3& actual, const Vec3& expected) {
  // max |component|: own::length would underflow for the 1e-200 cases.
  const double tolerance = kFewUlps * own::max_abs(expected);
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

const Vec3 kTinyAxes[] = {{0.0, 1.0, 0.0}, {0.0, 0.0, -1.0}, {0.6, 0.0, 0.8}};

// checks: kin.vel_tiny_axis
TEST(TinyAxisRegion, QuatToVelKeepsTheAxisMujocoTakesX) {
  constexpr double kDt = 1e-12;
  for (const Vec3& axis : kTinyAxes) {
    for (const double angle : {2e-16, 1e-200}) {
      const Quaternion q = own::turn(axis, angle);
      expect_relatively_near(quat_to_vel(q, kDt), own::scaled(axis, angle / kDt));
    }
    const Quaternion q = own::turn(axis, 2e-16);
    expect_relatively_near(mj::quat_to_vel(q, kDt), Vec3{2e-16 / kDt, 0.0, 0.0});
  }
}

TEST(TinyAxisRegion, SubQuatKeepsTheAxisMujocoTakesX) {
  for (const Vec3& axis : kTinyAxes) {
    const Quaternion qb = own::unit(Quaternion{0.9, 0.1, -0.3, 0.2});
    const Quaternion qa = own::hamilton(qb, own::turn(axis, 4e-16));
    // qb* qa is 4e-16 about axis, to rounding of qb's product (a few ulps of
    // 1 in each component, so only the direction of a 4e-16 turn is pinned
    // loosely here: what matters is that it is not +x).
    const Vec3 ours = sub_quat(qa, qb);
    const Vec3 theirs = mj::sub_quat(qa, qb);
    EXPECT_GT(dot(ours, axis), 0.0) << "ours turns about the axis";
    if (axis.x == 0.0) {
      EXPECT_EQ(theirs.y, 0.0) << "MuJoCo turns about +x";
      EXPECT_EQ(theirs.z, 0.0) << "MuJoCo turns about +x";
    }
  }
  // Exactly representable: qa = [1, 0, 0, 1e-16], qb = identity.
  expect_relatively_near(sub_quat(Quaternion{1.0, 0.0, 0.0, 1e-16}, Quaternion::identity()),
                         Vec3{0.0, 0.0, 2e-16});
  expect_relatively_near(mj::sub_quat(Quaternion{1.0, 0.0, 0.0, 1e-16}, Quaternion::identity()),
                         Vec3{2e-16, 0.0, 0.0});
}

TEST(TinyAxisRegion, QuatIntegrateKeepsTheAxisMujocoTakesX) {
  for (const Vec3& axis : kTinyAxes) {
    const Quaternion ours = quat_integrate(Quaternion::identity(), own::scaled(axis, 1e-16), 1e16);
    EXPECT_LE(max_abs_difference(ours, own::turn(axis, 1.0)), kProductRounding);
    const Quaternion theirs =
        mj::quat_integrate(Quaternion::identity(), own::scaled(axis, 1e-16), 1e16);
    EXPECT_LE(max_abs_difference(theirs, own::turn(Vec3{1.0, 0.0, 0.0}, 1.0)), kProductRounding);
  }
}

}  // namespace
}  // namespace transforms::diff
