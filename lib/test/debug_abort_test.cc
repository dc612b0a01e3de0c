// Every documented Debug abort (detail/assert.h: "transforms: <function>
// requires a unit quaternion, got [...]"), one death test per public function
// and per checked argument, each naming the function the user called. In a
// Release build the checks are compiled out and these tests are skipped; the
// Debug pass of the mutation suite (ci/sanitize.sh, clang Debug + ASan/UBSan)
// runs them, so a mutant that drops or weakens one check is killed there.
// Each test also runs the same call with unit input and expects no abort, so a
// check that fires on good input fails too.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <limits>
#include <vector>

#include "transforms/transforms.h"

namespace transforms {
namespace {

#ifdef NDEBUG
#define SKIP_WITHOUT_DEBUG_CHECKS() GTEST_SKIP() << "Release build: the Debug checks are off"
#else
#define SKIP_WITHOUT_DEBUG_CHECKS() static_cast<void>(0)
#endif

// Off unit by 1e-3, a million times kUnitNormTolerance: every check must see it.
const Quaternion kOff{1.001, 0.0, 0.0, 0.0};
const Quaternion kUnit = normalize(Quaternion{0.9, 0.1, -0.3, 0.2});

// A Frame whose rotation is off unit without the constructor seeing it: two
// frames each 0.8 tolerance from unit, composed (compose does not
// renormalize): 1.6 tolerances.
Frame off_unit_frame() {
  const double s = 1.0 + 0.8 * kUnitNormTolerance;
  const Frame drifted(Quaternion{s * kUnit.w, s * kUnit.x, s * kUnit.y, s * kUnit.z},
                      Vec3{1.0, 2.0, 3.0});
  return drifted.compose(drifted);
}

// The message's fixed part for `function`.
std::string requires_unit(const std::string& function) {
  return "transforms: " + function + " requires a unit quaternion";
}

// Runs `call` in a child and expects a clean exit: good input never aborts.
#define EXPECT_NO_ABORT(call) \
  EXPECT_EXIT(                \
      {                       \
        call;                 \
        std::exit(0);         \
      },                      \
      ::testing::ExitedWithCode(0), "")

TEST(DebugAbortTest, OffUnitFrameIsBeyondTheTolerance) {
  EXPECT_FALSE(is_unit(off_unit_frame().rotation()));
}

// checks: rot.debug_checks
TEST(DebugAbortTest, Rotation) {
  SKIP_WITHOUT_DEBUG_CHECKS();
  const Vec3 v{1.0, 2.0, 3.0};
  EXPECT_DEATH(static_cast<void>(quat_to_matrix(kOff)), requires_unit("quat_to_matrix"));
  EXPECT_DEATH(static_cast<void>(rotate_vector(kOff, v)), requires_unit("rotate_vector"));
  EXPECT_DEATH(static_cast<void>(rotate_vector_fast(kOff, v)), requires_unit("rotate_vector_fast"));
  EXPECT_NO_ABORT(static_cast<void>(quat_to_matrix(kUnit)));
  EXPECT_NO_ABORT(static_cast<void>(rotate_vector(kUnit, v)));
  EXPECT_NO_ABORT(static_cast<void>(rotate_vector_fast(kUnit, v)));
}

// The door's edge is kUnitNormTolerance itself: a quaternion 0.8 tolerances
// off unit passes, 1.6 tolerances off aborts (a door at half or twice the
// tolerance fails one of the two).
// checks: tol.unit_norm, rot.debug_checks
TEST(DebugAbortTest, TheDoorIsAtTheTolerance) {
  SKIP_WITHOUT_DEBUG_CHECKS();
  const Quaternion inside{1.0 + 0.8 * kUnitNormTolerance, 0.0, 0.0, 0.0};
  const Quaternion beyond{1.0 + 1.6 * kUnitNormTolerance, 0.0, 0.0, 0.0};
  ASSERT_TRUE(is_unit(inside));
  ASSERT_FALSE(is_unit(beyond));
  EXPECT_NO_ABORT(static_cast<void>(quat_to_matrix(inside)));
  EXPECT_DEATH(static_cast<void>(quat_to_matrix(beyond)), requires_unit("quat_to_matrix"));
}

// checks: lie.debug_checks
TEST(DebugAbortTest, Lie) {
  SKIP_WITHOUT_DEBUG_CHECKS();
  EXPECT_DEATH(static_cast<void>(quat_log(kOff)), requires_unit("quat_log"));
  EXPECT_DEATH(static_cast<void>(slerp(kOff, kUnit, 0.5)), requires_unit("slerp"));
  EXPECT_DEATH(static_cast<void>(slerp(kUnit, kOff, 0.5)), requires_unit("slerp"));
  EXPECT_DEATH(static_cast<void>(angular_distance(kOff, kUnit)), requires_unit("angular_distance"));
  EXPECT_DEATH(static_cast<void>(angular_distance(kUnit, kOff)), requires_unit("angular_distance"));
  EXPECT_NO_ABORT(static_cast<void>(quat_log(kUnit)));
  EXPECT_NO_ABORT(static_cast<void>(slerp(kUnit, kUnit, 0.5)));
  EXPECT_NO_ABORT(static_cast<void>(angular_distance(kUnit, kUnit)));
}

// checks: kin.debug_checks
TEST(DebugAbortTest, Kinematics) {
  SKIP_WITHOUT_DEBUG_CHECKS();
  EXPECT_DEATH(static_cast<void>(quat_to_vel(kOff, 0.1)), requires_unit("quat_to_vel"));
  EXPECT_DEATH(static_cast<void>(sub_quat(kOff, kUnit)), requires_unit("sub_quat"));
  EXPECT_DEATH(static_cast<void>(sub_quat(kUnit, kOff)), requires_unit("sub_quat"));
  EXPECT_NO_ABORT(static_cast<void>(quat_to_vel(kUnit, 0.1)));
  EXPECT_NO_ABORT(static_cast<void>(sub_quat(kUnit, kUnit)));
}

// checks: euler.debug_checks
TEST(DebugAbortTest, Euler) {
  SKIP_WITHOUT_DEBUG_CHECKS();
  const EulerSequence zyx = EulerSequence::parse("ZYX").value();
  EXPECT_DEATH(static_cast<void>(quat_to_euler(kOff, zyx)), requires_unit("quat_to_euler"));
  // quat_to_rpy's own name, not that of quat_to_euler, which it calls.
  EXPECT_DEATH(static_cast<void>(quat_to_rpy(kOff)), requires_unit("quat_to_rpy"));
  EXPECT_NO_ABORT(static_cast<void>(quat_to_euler(kUnit, zyx)));
  EXPECT_NO_ABORT(static_cast<void>(quat_to_rpy(kUnit)));
}

// checks: frame.debug_checks
TEST(DebugAbortTest, FrameConstructorAndMembers) {
  SKIP_WITHOUT_DEBUG_CHECKS();
  const Vec3 v{1.0, 2.0, 3.0};
  const Frame good(kUnit, v);
  const Frame bad = off_unit_frame();
  EXPECT_DEATH(static_cast<void>(Frame(kOff, v)), requires_unit("Frame"));
  EXPECT_DEATH(static_cast<void>(bad.rotation_matrix()), requires_unit("Frame::rotation_matrix"));
  EXPECT_DEATH(static_cast<void>(bad.transform_point(v)), requires_unit("Frame::transform_point"));
  EXPECT_DEATH(static_cast<void>(bad.transform_vector(v)),
               requires_unit("Frame::transform_vector"));
  EXPECT_DEATH(static_cast<void>(bad.inverse_transform_point(v)),
               requires_unit("Frame::inverse_transform_point"));
  EXPECT_DEATH(static_cast<void>(bad.compose(good)), requires_unit("Frame::compose"));
  EXPECT_DEATH(static_cast<void>(good.compose(bad)), requires_unit("Frame::compose"));
  EXPECT_DEATH(static_cast<void>(bad.inverse()), requires_unit("Frame::inverse"));
  EXPECT_DEATH(static_cast<void>(bad.between(good)), requires_unit("Frame::between"));
  EXPECT_DEATH(static_cast<void>(good.between(bad)), requires_unit("Frame::between"));
  EXPECT_NO_ABORT(static_cast<void>(good.rotation_matrix()));
  EXPECT_NO_ABORT(static_cast<void>(good.transform_point(v)));
  EXPECT_NO_ABORT(static_cast<void>(good.transform_vector(v)));
  EXPECT_NO_ABORT(static_cast<void>(good.inverse_transform_point(v)));
  EXPECT_NO_ABORT(static_cast<void>(good.compose(good)));
  EXPECT_NO_ABORT(static_cast<void>(good.inverse()));
  EXPECT_NO_ABORT(static_cast<void>(good.between(good)));
}

TEST(DebugAbortTest, Se3) {
  SKIP_WITHOUT_DEBUG_CHECKS();
  const Frame good(kUnit, Vec3{1.0, 2.0, 3.0});
  const Frame bad = off_unit_frame();
  EXPECT_DEATH(static_cast<void>(frame_log(bad)), requires_unit("frame_log"));
  EXPECT_DEATH(static_cast<void>(interpolate(bad, good, 0.5)), requires_unit("interpolate"));
  EXPECT_DEATH(static_cast<void>(interpolate(good, bad, 0.5)), requires_unit("interpolate"));
  EXPECT_NO_ABORT(static_cast<void>(frame_log(good)));
  EXPECT_NO_ABORT(static_cast<void>(interpolate(good, good, 0.5)));
}

// Where a doc says non-finite input gives NaN, it does, in Debug builds too:
// the NaN quaternion is the function's own (quat_exp's, the eigenvector's),
// not a caller's, so no check at a door inside may abort on it (they once
// did, naming Frame, Frame::compose or quat_to_matrix).
// checks: se3.exp_nan, se3.interpolate_nan
TEST(DebugAbortTest, NonFiniteInputGivesNaNNotAnAbort) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Frame good(kUnit, Vec3{1.0, 2.0, 3.0});
  Mat3 nan_matrix = Mat3::identity();
  nan_matrix(0, 1) = nan;
  EXPECT_NO_ABORT(static_cast<void>(frame_exp(Twist{{nan, 0.0, 0.0}, {1.0, 2.0, 3.0}})));
  EXPECT_NO_ABORT(static_cast<void>(interpolate(good, good, nan)));
  EXPECT_NO_ABORT(static_cast<void>(nearest_rotation(nan_matrix)));
}

// checks: batch.debug_checks
TEST(DebugAbortTest, Batch) {
  SKIP_WITHOUT_DEBUG_CHECKS();
  constexpr std::size_t kN = 5;
  Vec3Arrays in(kN), out(kN);
  std::vector<Vec3> in_aos(kN, Vec3{1.0, 2.0, 3.0}), out_aos(kN);
  EXPECT_DEATH(rotate_vectors(kOff, in.view(), out.view()), requires_unit("rotate_vectors"));
  EXPECT_DEATH(rotate_vectors(kOff, in_aos, out_aos), requires_unit("rotate_vectors"));
  EXPECT_NO_ABORT(rotate_vectors(kUnit, in.view(), out.view()));
  EXPECT_NO_ABORT(rotate_vectors(kUnit, in_aos, out_aos));
  // One bad quaternion among unit ones, first or last (a loop that starts one
  // late or stops one short misses it).
  QuaternionArrays q(kN);
  EXPECT_NO_ABORT(rotate_pairs(q.view(), in.view(), out.view()));
  for (const std::size_t bad : {std::size_t{0}, kN - 1}) {
    QuaternionArrays q_bad(kN);
    q_bad.set(bad, kOff);
    std::vector<Quaternion> q_aos(kN, kUnit);
    q_aos[bad] = kOff;
    EXPECT_DEATH(rotate_pairs(q_bad.view(), in.view(), out.view()), requires_unit("rotate_pairs"));
    EXPECT_DEATH(rotate_pairs(q_aos, in_aos, out_aos), requires_unit("rotate_pairs"));
  }
  std::vector<Quaternion> q_aos(kN, kUnit);
  EXPECT_NO_ABORT(rotate_pairs(q_aos, in_aos, out_aos));
}

}  // namespace
}  // namespace transforms
