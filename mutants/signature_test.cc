// mutation_signature_test: the facts the chapter's signatures say must SURVIVE
// each classic bug. A signature is what fails and what still passes; these are
// the "still passes" halves that no other suite states on the chapter's scene.
// They pass against the real toolkit and are run against every mutant like any
// suite; each one is killed by at least one other mutant (README.md, kill
// matrix), so none of them is a check that cannot fail.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "transforms/transforms.h"
#include "transforms_mujoco/mujoco_adapter.h"
#include "transforms_reference/arithmetic.h"
#include "transforms_reference/scene.h"

namespace transforms {
namespace {

namespace mj = transforms::mujoco;

// The chapter's scene (reference/scene.h).
const reference::ChapterScene kScene = reference::chapter_scene();
const Frame kWorldFromTee(kScene.world_from_tee, kScene.tee_origin_world);
const Vec3 kPusherWorld = kScene.pusher_world;

// Orthonormality of the images of the three basis vectors: each is a sandwich
// (two Hamilton products) or the fast form of one, ~10 roundings of unit-scale
// numbers, and a dot product adds 3 more; 64 eps leaves room and still rejects
// any rotation that is wrong by more than rounding.
constexpr double kRigidTol = 64 * 2.220446049250313e-16;
// Frame ops against MuJoCo's pose functions on the chapter's scene: same
// formulas, magnitudes ~0.2 m; a few roundings of numbers of that size.
constexpr double kPoseTol = 1e-16;

bool bit_identical(const Quaternion& a, const Quaternion& b) {
  return std::bit_cast<std::uint64_t>(a.w) == std::bit_cast<std::uint64_t>(b.w) &&
         std::bit_cast<std::uint64_t>(a.x) == std::bit_cast<std::uint64_t>(b.x) &&
         std::bit_cast<std::uint64_t>(a.y) == std::bit_cast<std::uint64_t>(b.y) &&
         std::bit_cast<std::uint64_t>(a.z) == std::bit_cast<std::uint64_t>(b.z);
}

std::vector<Quaternion> hard_and_random_rotations() {
  const double s = std::sqrt(0.5);
  std::vector<Quaternion> cases = {
      Quaternion::identity(),
      kScene.world_from_tee,                      // the chapter's tee
      Quaternion{0, 1, 0, 0},                     // half turn about x
      normalize(Quaternion{1e-9, s, -s, 1e-9}),   // just short of a half turn
      yaw_quaternion(1e-12),                      // tiny angle
      Quaternion{0.5, 0.5, 0.5, 0.5},             // third of a turn about the diagonal
      reference::negated(kScene.world_from_tee),  // the antipode of the tee's rotation
  };
  constexpr std::uint64_t kSeed = 20260503;  // fixed: the suite is deterministic
  std::mt19937_64 generator(kSeed);
  for (int i = 0; i < 64; ++i) cases.push_back(random_unit_quaternion(generator));
  return cases;
}

// quat-convention's alibi: the misread quaternion is still a unit quaternion,
// so points still move by a proper rotation (orthonormal, det +1) -- just the
// wrong one. Cannot catch: which rotation it is (that is the differential
// suite's job).
TEST(QuatConventionSignature, FramesStillMovePointsByAProperRotation) {
  for (const Quaternion& q : hard_and_random_rotations()) {
    SCOPED_TRACE(::testing::Message()
                 << "q = [" << q.w << ", " << q.x << ", " << q.y << ", " << q.z << "]");
    const Frame frame(q, Vec3{0.3, -0.2, 0.1});
    const Vec3 c0 = frame.transform_vector(Vec3{1, 0, 0});
    const Vec3 c1 = frame.transform_vector(Vec3{0, 1, 0});
    const Vec3 c2 = frame.transform_vector(Vec3{0, 0, 1});
    EXPECT_NEAR(dot(c0, c0), 1.0, kRigidTol);
    EXPECT_NEAR(dot(c1, c1), 1.0, kRigidTol);
    EXPECT_NEAR(dot(c2, c2), 1.0, kRigidTol);
    EXPECT_NEAR(dot(c0, c1), 0.0, kRigidTol);
    EXPECT_NEAR(dot(c0, c2), 0.0, kRigidTol);
    EXPECT_NEAR(dot(c1, c2), 0.0, kRigidTol);
    EXPECT_NEAR(dot(c0, cross(c1, c2)), 1.0, kRigidTol);  // det +1: proper, not a reflection
    EXPECT_TRUE(is_unit(frame.rotation()));
  }
}

// compose-order's alibi: two yaws commute, so the composed rotation is bit for
// bit the one mju_mulQuat gives -- in the right order and in the reversed one.
// Only the translation moves. Cannot catch: a wrong order for yaws (by design).
TEST(ComposeOrderSignature, TwoYawsComposeToTheBitIdenticalRotation) {
  const Frame tee_from_pusher(kScene.tee_from_pusher,
                              kWorldFromTee.inverse_transform_point(kPusherWorld));
  const Quaternion truth = mj::mul_quat(kWorldFromTee.rotation(), tee_from_pusher.rotation());
  EXPECT_TRUE(bit_identical(kWorldFromTee.compose(tee_from_pusher).rotation(), truth));
  EXPECT_TRUE(bit_identical(tee_from_pusher.compose(kWorldFromTee).rotation(), truth));
}

// point-vs-frame's alibi: the frame itself is right -- it moves tee points into
// the world as mju_trnVecPose does, and its inverse is mju_negPose's -- only
// the direction in which it was applied to a world point is wrong.
TEST(PointVsFrameSignature, TheFrameAndItsInverseStillAgreeWithMuJoCo) {
  const Vec3 p_tee{0.03, -0.01, 0.02};
  const Vec3 expected = mj::trn_vec_pose(kWorldFromTee, p_tee);
  const Vec3 actual = kWorldFromTee.transform_point(p_tee);
  EXPECT_NEAR(actual.x, expected.x, kPoseTol);
  EXPECT_NEAR(actual.y, expected.y, kPoseTol);
  EXPECT_NEAR(actual.z, expected.z, kPoseTol);
  const mj::Pose tee_from_world = mj::neg_pose(kWorldFromTee);
  const Frame ours = kWorldFromTee.inverse();
  EXPECT_NEAR(ours.translation().x, tee_from_world.pos.x, kPoseTol);
  EXPECT_NEAR(ours.translation().y, tee_from_world.pos.y, kPoseTol);
  EXPECT_NEAR(ours.translation().z, tee_from_world.pos.z, kPoseTol);
  EXPECT_TRUE(bit_identical(ours.rotation(), tee_from_world.quat));
}

}  // namespace
}  // namespace transforms
