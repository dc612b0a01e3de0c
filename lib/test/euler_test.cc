#include "transforms/euler.h"

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>

#include "expect.h"

namespace transforms {
namespace {

// Two Hamilton products of turns from sin/cos: a few ulps per component.
constexpr double kComposeTol = 4 * kUnitTol;
// Angles recovered by atan2 away from gimbal lock: a few ulps of pi.
constexpr double kAngleTol = 8 * kUnitTol * pi;
// Just outside gimbal lock the outer angles are ill-conditioned: ~eps / (b/2).
constexpr double kNearLockAngleTol = 1e-7;

Quaternion turn(Vec3 axis, double angle) { return axis_angle_to_quat(axis, angle); }
const Vec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

double angle_between(const Quaternion& a, const Quaternion& b) {
  return 2.0 * std::atan2(norm(quat_multiply(quat_conjugate(a), b).vec()),
                          std::fabs(quat_multiply(quat_conjugate(a), b).w));
}

// checks: euler.intrinsic
TEST(EulerToQuatTest, IntrinsicZyxIsProductOfBodyTurns) {
  const Quaternion expected =
      quat_multiply(quat_multiply(turn(kZ, 0.3), turn(kY, -0.7)), turn(kX, 1.2));
  expect_near(euler_to_quat("ZYX", {0.3, -0.7, 1.2}), expected, kComposeTol);
}

// checks: euler.extrinsic, euler.reversal
TEST(EulerToQuatTest, ExtrinsicIsIntrinsicReversed) {
  // "xyz" (a, b, c) and "ZYX" (c, b, a) are the same rotation (scipy's rule).
  for (const EulerSequence s : all_euler_sequences()) {
    if (!s.intrinsic()) continue;
    const std::string_view n = s.name();
    const char reversed[4] = {static_cast<char>(n[2] - 'X' + 'x'),
                              static_cast<char>(n[1] - 'X' + 'x'),
                              static_cast<char>(n[0] - 'X' + 'x'), 0};
    const EulerSequence extrinsic = EulerSequence::parse(reversed).value();
    expect_near(euler_to_quat(extrinsic, {0.4, 1.1, -2.5}), euler_to_quat(s, {-2.5, 1.1, 0.4}),
                kComposeTol);
  }
}

// checks: euler.ranges
TEST(QuatToEulerTest, RoundTripEverySequence) {
  for (const EulerSequence s : all_euler_sequences()) {
    const EulerAngles angles{0.4, s.proper() ? 1.1 : -0.6, -2.5};
    const EulerDecomposition back = quat_to_euler(euler_to_quat(s, angles), s);
    EXPECT_FALSE(back.gimbal_lock) << s.name();
    EXPECT_NEAR(back.angles.first, angles.first, kAngleTol) << s.name();
    EXPECT_NEAR(back.angles.second, angles.second, kAngleTol) << s.name();
    EXPECT_NEAR(back.angles.third, angles.third, kAngleTol) << s.name();
  }
}

// checks: euler.sign_insensitive
TEST(QuatToEulerTest, AntipodeGivesSameAngles) {
  const Quaternion q = euler_to_quat("YXZ", {2.9, 0.3, -3.0});
  const EulerDecomposition a = quat_to_euler(q, "YXZ"), b = quat_to_euler(quat_negate(q), "YXZ");
  EXPECT_NEAR(a.angles.first, b.angles.first, kAngleTol);
  EXPECT_NEAR(a.angles.second, b.angles.second, kAngleTol);
  EXPECT_NEAR(a.angles.third, b.angles.third, kAngleTol);
}

// The doc: q and -q give the same angles, bit for bit. On a half turn the
// first angle was +pi for q and -pi for -q ("ZYX", [0, 0, 0, 1]); next to
// one, pi - 1 ulp against -pi + 1 ulp.
// checks: euler.sign_insensitive
TEST(QuatToEulerTest, AntipodeGivesSameAnglesOnAndNextToHalfTurns) {
  const double r = std::sqrt(0.5);
  for (const Quaternion q :
       {Quaternion{0, 0, 0, 1}, Quaternion{0, 1, 0, 0}, Quaternion{0, 0, 1, 0},
        Quaternion{0, r, r, 0}, Quaternion{0, r, 0, -r}, normalize(Quaternion{0, 1, 2, 3}),
        normalize(Quaternion{1e-17, 0, 0, 1}), normalize(Quaternion{1e-12, 0.6, 0.8, 0}),
        euler_to_quat("ZYX", {pi, 0.3, -pi}), euler_to_quat("xzx", {pi, 2.0, pi})}) {
    for (const EulerSequence s : all_euler_sequences()) {
      const EulerDecomposition a = quat_to_euler(q, s), b = quat_to_euler(quat_negate(q), s);
      EXPECT_EQ(a.angles, b.angles) << s.name() << " [" << q.w << ", " << q.x << ", " << q.y
                                    << ", " << q.z << "]";
      EXPECT_EQ(a.gimbal_lock, b.gimbal_lock) << s.name();
    }
  }
}

// checks: euler.gimbal_lock
TEST(QuatToEulerTest, GimbalLockSetsThirdToZero) {
  for (const EulerSequence s : all_euler_sequences()) {
    for (const double offset : {0.0, 1e-8, -1e-8}) {
      for (const double lock : {0.0, pi}) {  // proper: 0 or pi; Tait-Bryan: -pi/2 or pi/2
        double middle = s.proper() ? lock + offset : lock - 0.5 * pi + offset;
        if (s.proper() && middle < 0.0) middle = -middle;
        if (s.proper() && middle > pi) middle = 2 * pi - middle;
        const Quaternion q = euler_to_quat(s, {0.3, middle, 0.5});
        const EulerDecomposition e = quat_to_euler(q, s);
        EXPECT_TRUE(e.gimbal_lock) << s.name() << " middle " << middle;
        EXPECT_EQ(e.angles.third, 0.0) << s.name();
        // +0.0, never -0.0 (which compares equal to 0.0 but prints as "-0").
        EXPECT_FALSE(std::signbit(e.angles.third)) << s.name() << " middle " << middle;
        // The angles given back rebuild the rotation to within the offset.
        EXPECT_LT(angle_between(euler_to_quat(s, e.angles), q), 2e-8) << s.name();
      }
    }
  }
}

// checks: euler.middle_accurate
TEST(QuatToEulerTest, JustOutsideGimbalLockKeepsAllThree) {
  const EulerAngles angles{0.3, 0.5 * pi - 1e-6, 0.5};
  const EulerDecomposition e = quat_to_euler(euler_to_quat("ZYX", angles), "ZYX");
  EXPECT_FALSE(e.gimbal_lock);
  EXPECT_NEAR(e.angles.first, 0.3, kNearLockAngleTol);
  EXPECT_NEAR(e.angles.third, 0.5, kNearLockAngleTol);
}

// checks: euler.parse
TEST(EulerSequenceTest, ParseRejectsBadNames) {
  EXPECT_TRUE(EulerSequence::parse("ZYX").ok());
  EXPECT_TRUE(EulerSequence::parse("xzx").ok());
  for (const char* bad : {"ZZX", "XYY", "xYz", "XY", "XYZW", "abc", ""}) {
    const Result<EulerSequence> r = EulerSequence::parse(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().code, ErrorCode::kBadSequence);
  }
  EXPECT_EQ(all_euler_sequences().size(), 24u);
}

// checks: euler.to_quat_checked, euler.checked_errors
TEST(EulerCheckedTest, RejectsBadInput) {
  EXPECT_EQ(
      euler_to_quat_checked("XYZ", {std::numeric_limits<double>::quiet_NaN(), 0, 0}).error().code,
      ErrorCode::kNonFinite);
  EXPECT_EQ(quat_to_euler_checked(Quaternion{2, 0, 0, 0}, "XYZ").error().code, ErrorCode::kNotUnit);
  EXPECT_EQ(
      quat_to_euler_checked(Quaternion{std::numeric_limits<double>::quiet_NaN(), 0, 0, 0}, "XYZ")
          .error()
          .code,
      ErrorCode::kNonFinite);
}

// checks: rpy.to_quat, rpy.ranges, rpy.sign_insensitive
TEST(RollPitchYawTest, IsDrakesRzRyRx) {
  const RollPitchYaw rpy{0.2, -0.4, 1.3};
  const Mat3 expected = quat_to_matrix(turn(kZ, 1.3)) * quat_to_matrix(turn(kY, -0.4)) *
                        quat_to_matrix(turn(kX, 0.2));
  expect_near(quat_to_matrix(rpy_to_quat(rpy)), expected, 8 * kUnitTol);
  bool lock = true;
  const RollPitchYaw back = quat_to_rpy(rpy_to_quat(rpy), &lock);
  EXPECT_FALSE(lock);
  EXPECT_NEAR(back.roll, 0.2, kAngleTol);
  EXPECT_NEAR(back.pitch, -0.4, kAngleTol);
  EXPECT_NEAR(back.yaw, 1.3, kAngleTol);
}

// Within kGimbalLockAngle (1e-7) of the singular middle angle is gimbal lock,
// beyond it not: 0.75 and 1.5 times the stated threshold (so a threshold
// moved by x0.5 or by x2 shows), on both sides of both singular values, in
// every sequence. (The middle angle is accurate to ~1 ulp there.)
constexpr double kStatedGimbalLockAngle = 1e-7;
// checks: tol.gimbal_lock
TEST(QuatToEulerTest, GimbalLockIsFlaggedWithinTheStatedAngleOnly) {
  for (const EulerSequence s : all_euler_sequences()) {
    const double singular[2] = {s.proper() ? 0.0 : -0.5 * pi, s.proper() ? pi : 0.5 * pi};
    for (int side = 0; side < 2; ++side) {
      const double inward = side == 0 ? 1.0 : -1.0;  // towards the range's inside
      for (const auto& [factor, locked] : {std::pair{0.75, true}, std::pair{1.5, false}}) {
        const double middle = singular[side] + inward * factor * kStatedGimbalLockAngle;
        const EulerDecomposition e = quat_to_euler(euler_to_quat(s, {0.3, middle, 0.5}), s);
        EXPECT_EQ(e.gimbal_lock, locked) << s.name() << " middle " << middle;
      }
    }
  }
}

// A half turn of an outer angle comes back as +pi or -pi, and always as the
// same one: this table is today's choice per sequence (read from the library
// on 2026-12-22, then frozen), so a changed wrap of +pi against -pi shows.
// The input is the half turn written with +pi and with -pi (the same rotation
// to rounding).
// checks: euler.sign_insensitive, euler.ranges
TEST(QuatToEulerTest, HalfTurnOfTheFirstAngleKeepsItsSign) {
  // The sign of the first angle for euler_to_quat(s, {+-pi, middle, 0.2}).
  const std::pair<const char*, double> expected[] = {
      {"XYX", -1}, {"XZX", -1}, {"YXY", -1}, {"YZY", -1}, {"ZXZ", -1}, {"ZYZ", -1},
      {"XYZ", -1}, {"XZY", +1}, {"YXZ", +1}, {"YZX", -1}, {"ZXY", -1}, {"ZYX", +1},
      {"xyx", -1}, {"xzx", -1}, {"yxy", -1}, {"yzy", -1}, {"zxz", -1}, {"zyz", -1},
      {"xyz", +1}, {"xzy", -1}, {"yxz", -1}, {"yzx", +1}, {"zxy", +1}, {"zyx", -1}};
  for (const auto& [name, sign] : expected) {
    const EulerSequence s = EulerSequence::parse(name).value();
    const double middle = s.proper() ? 0.7 : 0.3;
    for (const double first : {pi, -pi}) {
      const Quaternion q = euler_to_quat(s, {first, middle, 0.2});
      for (const Quaternion& r : {q, quat_negate(q)}) {
        const EulerDecomposition e = quat_to_euler(r, s);
        EXPECT_EQ(e.angles.first, sign * pi) << name << " from " << first;
        EXPECT_EQ(quat_to_euler(r, s).angles.third, quat_to_euler(q, s).angles.third) << name;
      }
    }
  }
}

// Roll-pitch-yaw exactly at gimbal lock (pitch +-pi/2): yaw is +0.0, the flag
// is set, and roll carries the rest (roll - yaw at +pi/2's R, roll + yaw at
// -pi/2's, by R = Rz(yaw) Ry(pitch) Rx(roll)). Just outside, no flag.
// checks: rpy.gimbal_lock
TEST(RollPitchYawTest, AtGimbalLockYawIsZeroAndRollCarriesTheRest) {
  for (const double pitch : {0.5 * pi, -0.5 * pi}) {
    bool lock = false;
    const RollPitchYaw got = quat_to_rpy(rpy_to_quat({0.3, pitch, 0.2}), &lock);
    EXPECT_TRUE(lock) << "pitch " << pitch;
    EXPECT_EQ(got.yaw, 0.0) << "pitch " << pitch;
    EXPECT_FALSE(std::signbit(got.yaw)) << "pitch " << pitch;
    EXPECT_NEAR(got.roll, pitch > 0 ? 0.3 - 0.2 : 0.3 + 0.2, kAngleTol) << "pitch " << pitch;
    EXPECT_NEAR(got.pitch, pitch, kAngleTol);
    // The same with the flag not asked for.
    const RollPitchYaw unflagged = quat_to_rpy(rpy_to_quat({0.3, pitch, 0.2}));
    EXPECT_EQ(unflagged.yaw, 0.0);
    EXPECT_EQ(unflagged.roll, got.roll);
    const double outside = pitch - std::copysign(1.5 * kStatedGimbalLockAngle, pitch);
    (void)quat_to_rpy(rpy_to_quat({0.3, outside, 0.2}), &lock);
    EXPECT_FALSE(lock) << "pitch " << outside;
  }
}

// checks: euler.all_sequences
TEST(EulerSequenceTest, AllSequencesAreTheTwelveIntrinsicThenTheTwelveExtrinsic) {
  const auto all = all_euler_sequences();
  for (std::size_t n = 0; n < all.size(); ++n) {
    EXPECT_EQ(all[n].intrinsic(), n < 12) << all[n].name();
    EXPECT_TRUE(EulerSequence::is_valid_name(all[n].name()));
    for (std::size_t m = 0; m < n; ++m) EXPECT_NE(all[n].name(), all[m].name());
  }
  EXPECT_EQ(all.size(), 24u);
}

// The checked conversions' messages name the input as documented.
// checks: euler.to_quat_checked, result.message_names_input
TEST(EulerCheckedTest, MessagesNameTheAngles) {
  EXPECT_TRUE(testing::is_error(
      euler_to_quat_checked("ZYX", {0.5, std::numeric_limits<double>::infinity(), -2.0}),
      ErrorCode::kNonFinite,
      "euler_to_quat_checked: angles (0.5, inf, -2) have a non-finite component"));
}

// Over seeded random rotations (either sign): roll and yaw in [-pi, pi],
// pitch in [-pi/2, pi/2], and q and -q give the same angles and flag, bit for
// bit.
// checks: rpy.ranges, rpy.sign_insensitive
TEST(RollPitchYawTest, RangesAndTheSameAnglesForQAndMinusQ) {
  std::mt19937_64 rng(1222);
  for (int n = 0; n < 500; ++n) {
    const Quaternion q = random_unit_quaternion(rng);
    bool lock = true, lock_negated = false;
    const RollPitchYaw a = quat_to_rpy(q, &lock);
    const RollPitchYaw b = quat_to_rpy(quat_negate(q), &lock_negated);
    EXPECT_LE(std::fabs(a.roll), pi);
    EXPECT_LE(std::fabs(a.yaw), pi);
    EXPECT_LE(std::fabs(a.pitch), 0.5 * pi);
    EXPECT_EQ(a.roll, b.roll) << "q " << n;
    EXPECT_EQ(a.pitch, b.pitch) << "q " << n;
    EXPECT_EQ(a.yaw, b.yaw) << "q " << n;
    EXPECT_EQ(lock, lock_negated);
  }
}

// A non-finite angle gives NaN (not a finite, silently wrong rotation).
// checks: euler.to_quat_nan
TEST(EulerToQuatTest, NonFiniteAngleGivesNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const EulerSequence s : all_euler_sequences()) {
    for (int k = 0; k < 3; ++k) {
      for (const double bad : {nan, inf}) {
        EulerAngles angles{0.3, 0.2, 0.1};
        (k == 0 ? angles.first : k == 1 ? angles.second : angles.third) = bad;
        const Quaternion q = euler_to_quat(s, angles);
        EXPECT_TRUE(std::isnan(q.w) || std::isnan(q.x) || std::isnan(q.y) || std::isnan(q.z))
            << s.name() << " angle " << k;
      }
    }
  }
}

}  // namespace
}  // namespace transforms
