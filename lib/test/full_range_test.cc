// Issue 15: the whole double range, and the Debug checks at the public door.
// One test per item of the issue (L1-L7), each with the issue's own input;
// expected values are computed from exact scalings (powers of two), from the
// same rotation at ordinary scale, or from sin/cos of the angle.
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <new>
#include <stdexcept>

#include "expect.h"
#include "transforms/batch.h"
#include "transforms/se3.h"

namespace transforms {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// A norm computed by scaling and a 3- or 4-term sum of squares is within a
// few roundings of the exact one: 4 eps relative covers the sum (3 roundings),
// the sqrt (1/2) and the exact power-of-two scaling (0).
constexpr double kNormRelTol = 4 * kEps;
// Subnormal results lie on a grid of this spacing; one that went through a
// halving (quat_exp's r / 2) may be off by one step of it.
constexpr double kSubnormalStep = std::numeric_limits<double>::denorm_min();

// How far |q| is from 1 in the L6 report: passes is_unit (1e-9), but
// the product of two such quaternions is off by 1.2e-9.
constexpr double kDrift = 6e-10;

Quaternion drifted(const Quaternion& unit) {
  const double s = 1.0 + kDrift;
  return Quaternion{s * unit.w, s * unit.x, s * unit.y, s * unit.z};
}

// --- L1: the norm neither overflows nor underflows for finite input ---------

// checks: vec.norm_full_range
TEST(FullRangeNormTest, AboveSqrtOfDblMaxIsExact) {
  // 3-4-5 scaled by 1e200: the sum of squares is 2.5e401, far beyond DBL_MAX.
  const double n = norm(Vec3{3e200, 4e200, 0.0});
  EXPECT_NEAR(n, 5e200, kNormRelTol * 5e200);
  EXPECT_EQ(norm(Vec3{DBL_MAX, 0.0, 0.0}), DBL_MAX);
  EXPECT_NEAR(quat_norm(Quaternion{0.0, 3e200, 0.0, 4e200}), 5e200, kNormRelTol * 5e200);
}

// checks: vec.norm_full_range
TEST(FullRangeNormTest, SubnormalIsExact) {
  // 3-4-5 at 2^-1060: every value is exactly representable (subnormal), so the
  // norm is exact; the plain sum of squares underflows to 0.
  const double unit = std::ldexp(1.0, -1060);
  EXPECT_EQ(norm(Vec3{3 * unit, 4 * unit, 0.0}), 5 * unit);
  EXPECT_EQ(quat_norm(Quaternion{3 * unit, 0.0, 4 * unit, 0.0}), 5 * unit);
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(norm(Vec3{0.0, tiny, 0.0}), tiny);
}

// checks: quat.norm_nan, vec.norm_nan
TEST(FullRangeNormTest, NonFinitePropagates) {
  EXPECT_TRUE(std::isnan(norm(Vec3{std::numeric_limits<double>::quiet_NaN(), 1e300, 0.0})));
  EXPECT_EQ(norm(Vec3{std::numeric_limits<double>::infinity(), 1e300, 0.0}),
            std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(
      quat_norm(Quaternion{1e-300, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0})));
}

// checks: lie.exp_full_range
TEST(FullRangeL1Test, QuatExpOfHugeVectorIsItsRotation) {
  const Quaternion q = quat_exp(Vec3{1e155, 0.0, 0.0});
  const double half = 0.5e155;
  expect_near(q, Quaternion{std::cos(half), std::sin(half), 0.0, 0.0}, kUnitTol);
}

TEST(FullRangeL1Test, QuatZToVecOfHugeVectorIsTheOrdinaryOne) {
  expect_near(quat_z_to_vec(Vec3{1e200, 1e200, 0.0}), quat_z_to_vec(Vec3{1.0, 1.0, 0.0}), kUnitTol);
  EXPECT_EQ(quat_z_to_vec(Vec3{0.0, 0.0, -1e200}), (Quaternion{0.0, 1.0, 0.0, 0.0}));
  // Even |v| above DBL_MAX (the norm itself is not representable).
  expect_near(quat_z_to_vec(Vec3{DBL_MAX, DBL_MAX, 0.0}), quat_z_to_vec(Vec3{1.0, 1.0, 0.0}),
              kUnitTol);
}

// checks: kin.integrate_axis_any_length
TEST(FullRangeL1Test, QuatIntegrateHugeSpeedTinyTime) {
  // |vel| scale = 1 rad about +x.
  const Quaternion q = quat_integrate(Quaternion::identity(), Vec3{1e200, 0.0, 0.0}, 1e-200);
  expect_near(q, axis_angle_to_quat(Vec3{1.0, 0.0, 0.0}, 1.0), 2 * kUnitTol);
}

TEST(FullRangeL1Test, QuatIntegrateSubnormalSpeedKeepsTheAngle) {
  // |vel| = sqrt(2) 2^-1040 is subnormal (34 significant bits), yet the angle
  // scale |vel| = sqrt(2) 2^-17 (scale = 2^1023) is an ordinary number: the
  // angle must not inherit the rounding of |vel| (found by fuzz_kinematics).
  const double tiny = std::ldexp(1.0, -1040);
  const double scale = std::ldexp(1.0, 1023);
  const double angle = std::sqrt(2.0) * std::ldexp(1.0, -17);
  const Quaternion q = quat_integrate(Quaternion::identity(), Vec3{tiny, tiny, 0.0}, scale);
  const double expected = std::sin(0.5 * angle) / std::sqrt(2.0);
  EXPECT_NEAR(q.x, expected, kNormRelTol * expected);
  EXPECT_NEAR(q.y, expected, kNormRelTol * expected);
}

// --- L2: vel == 0 returns normalize(q), whatever the scale -------------------

// checks: kin.integrate_zero_vel
TEST(FullRangeL2Test, ZeroVelocityInfiniteScaleIsNormalizedQ) {
  const Quaternion q{0.9, 0.1, -0.3, 0.2};
  EXPECT_EQ(quat_integrate(q, Vec3{0.0, 0.0, 0.0}, std::numeric_limits<double>::infinity()),
            normalize(q));
}

// --- L3: a tiny nonzero vector keeps its direction ---------------------------

// checks: kin.integrate_axis_any_length
TEST(FullRangeL3Test, QuatIntegrateTinyVelocityKeepsItsAxis) {
  const Quaternion q = quat_integrate(Quaternion::identity(), Vec3{0.0, 1e-16, 0.0}, 1e16);
  expect_near(q, axis_angle_to_quat(Vec3{0.0, 1.0, 0.0}, 1.0), 2 * kUnitTol);
}

// checks: kin.vel_tiny_axis
TEST(FullRangeL3Test, QuatToVelTinyRotationKeepsItsAxis) {
  // [1, 0, s, 0] with s = 1e-16 is a turn of 2 s about +y (w rounds to 1).
  const Vec3 vel = quat_to_vel(Quaternion{1.0, 0.0, 1e-16, 0.0}, 1e-12);
  expect_near(vel, Vec3{0.0, 2e-4, 0.0}, kUnitTol * 2e-4);
  const Vec3 r = sub_quat(Quaternion{1.0, 0.0, 0.0, 1e-16}, Quaternion::identity());
  expect_near(r, Vec3{0.0, 0.0, 2e-16}, kUnitTol * 2e-16);
}

// --- L4: quat_log of a tiny rotation is not zero -----------------------------

// checks: lie.log_tiny
TEST(FullRangeL4Test, LogOfTinyRotationRoundTrips) {
  for (const double angle : {1.88e-183, 1e-300, 1e-310}) {
    const Vec3 r = quat_log(quat_exp(Vec3{angle, 0.0, 0.0}));
    EXPECT_NEAR(r.x, angle, std::fmax(kNormRelTol * angle, 2 * kSubnormalStep))
        << "angle " << angle;
    EXPECT_EQ(r.y, 0.0);
    EXPECT_EQ(r.z, 0.0);
  }
}

// --- L5: batch container sizes are checked before any arithmetic ------------

// checks: batch.too_many
TEST(FullRangeL5Test, ImpossibleSizesThrowLengthError) {
  EXPECT_THROW(Vec3Arrays(SIZE_MAX), std::length_error);
  EXPECT_THROW(Vec3Arrays(SIZE_MAX / 3 + 1), std::length_error);
  EXPECT_THROW(QuaternionArrays(SIZE_MAX), std::length_error);
  EXPECT_THROW(QuaternionArrays(std::size_t{1} << 62), std::length_error);
  // An ordinary size still works.
  EXPECT_EQ(Vec3Arrays(5).size(), 5U);
  EXPECT_EQ(QuaternionArrays(5).get(4), Quaternion::identity());
}

// --- L6 / L7: Debug checks at the door, with the public name -----------------
// Release builds compile the checks out (documented), so these only run in a
// build without NDEBUG (ci/sanitize.sh's Debug build; ctest -L unit there).

#ifdef NDEBUG
#define SKIP_WITHOUT_DEBUG_CHECKS() GTEST_SKIP() << "Release build: the Debug checks are off"
#else
#define SKIP_WITHOUT_DEBUG_CHECKS() static_cast<void>(0)
#endif

const Quaternion kTilted = normalize(Quaternion{0.9, 0.1, -0.3, 0.2});

// checks: frame.compose_no_renormalize
TEST(FullRangeL6Test, DriftWithinToleranceNeverAbortsInside) {
  SKIP_WITHOUT_DEBUG_CHECKS();
  const Quaternion q = drifted(kTilted);
  ASSERT_TRUE(is_unit(q));
  EXPECT_EXIT(
      {
        static_cast<void>(slerp(q, q, 0.5));
        static_cast<void>(Frame(q, Vec3{}).compose(Frame(q, Vec3{})));
        static_cast<void>(sub_quat(q, quat_conjugate(q)));
        std::exit(0);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST(FullRangeL6Test, SE3OfDriftedFramesNeverAbortsInside) {
  SKIP_WITHOUT_DEBUG_CHECKS();
  const Frame a(drifted(kTilted), Vec3{1.0, 2.0, 3.0});
  const Frame b(drifted(quat_conjugate(kTilted)), Vec3{-1.0, 0.5, 0.0});
  EXPECT_EXIT(
      {
        static_cast<void>(a.between(b));
        static_cast<void>(interpolate(a, b, 0.5));
        std::exit(0);
      },
      ::testing::ExitedWithCode(0), "");
  EXPECT_DEATH(static_cast<void>(interpolate(Frame(), a.compose(a), 0.5)),
               "interpolate requires a unit quaternion");
}

// checks: frame.debug_checks
TEST(FullRangeL6Test, DriftedFrameIsRejectedByThePublicMethod) {
  SKIP_WITHOUT_DEBUG_CHECKS();
  const Frame f(drifted(kTilted), Vec3{1.0, 2.0, 3.0});
  const Frame ff = f.compose(f);  // 1.2e-9 from unit: compose does not renormalize
  EXPECT_DEATH(static_cast<void>(ff.transform_point(Vec3{1.0, 0.0, 0.0})),
               "Frame::transform_point requires a unit quaternion");
  EXPECT_DEATH(static_cast<void>(ff.compose(f)), "Frame::compose requires a unit quaternion");
  EXPECT_DEATH(static_cast<void>(ff.inverse()), "Frame::inverse requires a unit quaternion");
}

// checks: kin.debug_checks
TEST(FullRangeL7Test, SubQuatChecksItsOwnArguments) {
  SKIP_WITHOUT_DEBUG_CHECKS();
  EXPECT_DEATH(
      static_cast<void>(sub_quat(Quaternion{2.0, 0.0, 0.0, 0.0}, Quaternion{0.5, 0.0, 0.0, 0.0})),
      "sub_quat requires a unit quaternion");
  EXPECT_DEATH(static_cast<void>(sub_quat(Quaternion{2.0, 0.0, 0.0, 0.0}, Quaternion::identity())),
               "sub_quat requires a unit quaternion");
  EXPECT_DEATH(static_cast<void>(slerp(Quaternion{2.0, 0.0, 0.0, 0.0}, kTilted, 0.5)),
               "slerp requires a unit quaternion");
}

}  // namespace
}  // namespace transforms
