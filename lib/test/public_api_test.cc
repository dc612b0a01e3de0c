// The public functions' promises that coverage found no check of: the checked
// functions' success paths (the same bits as the unchecked function), each
// component's own non-finite test, equality on each member, the default Frame,
// Result's throwing value() on both overloads, quat_dot and quat_to_rpy
// without its flag. Inputs differ in every component, so a check looking at
// the wrong component, or a success path returning something else, fails.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "transforms/transforms.h"

namespace transforms {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A value with three or four distinct components, with component i replaced.
std::array<double, 3> with3(std::array<double, 3> v, std::size_t i, double bad) {
  v[i] = bad;
  return v;
}
std::array<double, 4> with4(std::array<double, 4> v, std::size_t i, double bad) {
  v[i] = bad;
  return v;
}
Quaternion quat_of(const std::array<double, 4>& c) { return Quaternion{c[0], c[1], c[2], c[3]}; }

const std::array<double, 3> kAngles{0.3, -1.1, 2.0};
const std::array<double, 4> kUnitish{0.5, -0.3, 0.7, 0.2};

// checks: euler.to_quat_checked
TEST(CheckedSuccessTest, EulerToQuatCheckedIsEulerToQuat) {
  const EulerAngles angles{kAngles[0], kAngles[1], kAngles[2]};
  for (const EulerSequence s : all_euler_sequences()) {
    const auto r = euler_to_quat_checked(s, angles);
    ASSERT_TRUE(r.ok()) << s.name();
    EXPECT_EQ(r.value(), euler_to_quat(s, angles)) << s.name();
  }
}

// checks: euler.checked_errors
TEST(CheckedSuccessTest, QuatToEulerCheckedIsQuatToEuler) {
  const Quaternion q = normalize(quat_of(kUnitish));
  for (const EulerSequence s : all_euler_sequences()) {
    const auto r = quat_to_euler_checked(q, s);
    ASSERT_TRUE(r.ok()) << s.name();
    const EulerDecomposition plain = quat_to_euler(q, s);
    EXPECT_EQ(r.value().angles, plain.angles) << s.name();
    EXPECT_EQ(r.value().gimbal_lock, plain.gimbal_lock) << s.name();
  }
}

TEST(QuatToRpyTest, FlagIsOptional) {
  const Quaternion q = normalize(quat_of(kUnitish));
  bool lock = true;
  const RollPitchYaw with_flag = quat_to_rpy(q, &lock);
  const RollPitchYaw without = quat_to_rpy(q, nullptr);
  EXPECT_FALSE(lock);
  EXPECT_EQ(without.roll, with_flag.roll);
  EXPECT_EQ(without.pitch, with_flag.pitch);
  EXPECT_EQ(without.yaw, with_flag.yaw);
}

// Each component on its own, NaN and infinite: a check that skips one
// component lets that one through.
TEST(NonFiniteEachComponentTest, EveryCheckedFunctionLooksAtEveryComponent) {
  for (const double bad : {kNaN, kInf, -kInf}) {
    for (std::size_t i = 0; i < 3; ++i) {
      const auto a = with3(kAngles, i, bad);
      const auto euler = euler_to_quat_checked("ZYX", EulerAngles{a[0], a[1], a[2]});
      ASSERT_FALSE(euler.ok()) << "angle " << i;
      EXPECT_EQ(euler.error().code, ErrorCode::kNonFinite) << "angle " << i;

      const auto v = with3({3.0, -4.0, 12.0}, i, bad);
      const auto n3 = normalize3_checked(Vec3{v[0], v[1], v[2]});
      ASSERT_FALSE(n3.ok()) << "vector component " << i;
      EXPECT_EQ(n3.error().code, ErrorCode::kNonFinite) << "vector component " << i;

      const auto frame = Frame::make_checked(Quaternion::identity(), Vec3{v[0], v[1], v[2]});
      ASSERT_FALSE(frame.ok()) << "translation component " << i;
      EXPECT_EQ(frame.error().code, ErrorCode::kNonFinite) << "translation component " << i;

      const Vec3 finite{0.1, -0.2, 0.3};
      for (const bool in_rotation : {true, false}) {
        const Vec3 bad_part{v[0], v[1], v[2]};
        const Twist twist = in_rotation ? Twist{bad_part, finite} : Twist{finite, bad_part};
        const auto exp = frame_exp_checked(twist);
        ASSERT_FALSE(exp.ok()) << (in_rotation ? "rotation" : "translation") << " " << i;
        EXPECT_EQ(exp.error().code, ErrorCode::kNonFinite) << i;
      }
    }
    for (std::size_t i = 0; i < 4; ++i) {
      const Quaternion q = quat_of(with4(kUnitish, i, bad));
      const auto n = normalize_checked(q);
      ASSERT_FALSE(n.ok()) << "quaternion component " << i;
      EXPECT_EQ(n.error().code, ErrorCode::kNonFinite) << "quaternion component " << i;
      const auto e = quat_to_euler_checked(q, "xyz");
      ASSERT_FALSE(e.ok()) << "quaternion component " << i;
      EXPECT_EQ(e.error().code, ErrorCode::kNonFinite) << "quaternion component " << i;
      const auto frame = Frame::make_checked(q, Vec3{});
      ASSERT_FALSE(frame.ok()) << "rotation component " << i;
      EXPECT_EQ(frame.error().code, ErrorCode::kNonFinite) << "rotation component " << i;
    }
  }
}

// == compares every member: a difference in any one of them is seen.
TEST(EqualityTest, EachMemberCounts) {
  const Quaternion q = quat_of(kUnitish);
  EXPECT_TRUE(q == quat_of(kUnitish));
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_FALSE(q == quat_of(with4(kUnitish, i, 9.0))) << "quaternion component " << i;
  }
  Mat3 m{};
  for (std::size_t i = 0; i < 9; ++i) m.m[i] = static_cast<double>(i) + 0.5;
  EXPECT_TRUE(m == m);
  for (std::size_t i = 0; i < 9; ++i) {
    Mat3 other = m;
    other.m[i] = -1.0;
    EXPECT_FALSE(m == other) << "matrix entry " << i;
  }
  const Quaternion r = normalize(q);
  const Frame f(r, Vec3{1.0, 2.0, 3.0});
  EXPECT_TRUE(f == Frame(r, Vec3{1.0, 2.0, 3.0}));
  EXPECT_FALSE(f == Frame(Quaternion::identity(), Vec3{1.0, 2.0, 3.0}));
  EXPECT_FALSE(f == Frame(r, Vec3{1.0, 2.0, -3.0}));
  const EulerAngles a{1.0, 2.0, 3.0};
  EXPECT_TRUE(a == (EulerAngles{1.0, 2.0, 3.0}));
  EXPECT_FALSE(a == (EulerAngles{0.0, 2.0, 3.0}));
  EXPECT_FALSE(a == (EulerAngles{1.0, 0.0, 3.0}));
  EXPECT_FALSE(a == (EulerAngles{1.0, 2.0, 0.0}));
  const Twist t{Vec3{1.0, 2.0, 3.0}, Vec3{4.0, 5.0, 6.0}};
  EXPECT_TRUE(t == (Twist{Vec3{1.0, 2.0, 3.0}, Vec3{4.0, 5.0, 6.0}}));
  EXPECT_FALSE(t == (Twist{Vec3{1.0, 2.0, 3.0}, Vec3{4.0, 5.0, 0.0}}));
  EXPECT_FALSE(t == (Twist{Vec3{0.0, 2.0, 3.0}, Vec3{4.0, 5.0, 6.0}}));
}

// checks: euler.sequence_accessors
TEST(EulerSequenceTest, EqualByName) {
  const EulerSequence zyx("ZYX");
  EXPECT_TRUE(zyx == EulerSequence("ZYX"));
  EXPECT_TRUE(zyx == EulerSequence::parse("ZYX").value());
  EXPECT_FALSE(zyx == EulerSequence("zyx"));  // same letters, extrinsic
  EXPECT_FALSE(zyx == EulerSequence("ZYZ"));
  EXPECT_FALSE(zyx == EulerSequence("XYX"));
}

// is_valid_name is public and constexpr: every way a name can be wrong.
// checks: euler.is_valid_name
TEST(EulerSequenceTest, IsValidNameRejectsEachWayOfBeingWrong) {
  EXPECT_TRUE(EulerSequence::is_valid_name("ZYX"));
  EXPECT_TRUE(EulerSequence::is_valid_name("xyz"));
  EXPECT_TRUE(EulerSequence::is_valid_name("XYX"));
  EXPECT_FALSE(EulerSequence::is_valid_name("ZY"));    // too short
  EXPECT_FALSE(EulerSequence::is_valid_name("ZYXZ"));  // too long
  EXPECT_FALSE(EulerSequence::is_valid_name("WYX"));   // first letter below X
  EXPECT_FALSE(EulerSequence::is_valid_name("[YX"));   // first letter above Z
  EXPECT_FALSE(EulerSequence::is_valid_name("ZWX"));   // a later letter below X
  EXPECT_FALSE(EulerSequence::is_valid_name("Z[X"));   // a later letter above Z
  EXPECT_FALSE(EulerSequence::is_valid_name("zwx"));   // lowercase, below x
  EXPECT_FALSE(EulerSequence::is_valid_name("z{x"));   // lowercase, above z
  EXPECT_FALSE(EulerSequence::is_valid_name("ZyX"));   // mixed case
  EXPECT_FALSE(EulerSequence::is_valid_name("zYx"));   // mixed case, lowercase first
  EXPECT_FALSE(EulerSequence::is_valid_name("ZZX"));   // first two equal
  EXPECT_FALSE(EulerSequence::is_valid_name("ZXX"));   // last two equal
}

// A non-finite weight is kBadWeight like a negative one (quat_mean_checked's doc).
// checks: mean_checked.errors
TEST(QuatMeanCheckedTest, NonFiniteWeightIsBad) {
  const std::array<Quaternion, 2> q{Quaternion::identity(), normalize(quat_of(kUnitish))};
  for (const double bad : {kNaN, kInf}) {
    const std::array<double, 2> weights{1.0, bad};
    const auto r = quat_mean_checked(q, weights);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().code, ErrorCode::kBadWeight) << bad;
  }
}

TEST(DefaultsTest, EulerAnglesAndRollPitchYawStartAtZero) {
  const EulerAngles angles{};
  EXPECT_EQ(angles, (EulerAngles{0.0, 0.0, 0.0}));
  const EulerAngles declared;
  EXPECT_EQ(declared.first, 0.0);
  EXPECT_EQ(declared.second, 0.0);
  EXPECT_EQ(declared.third, 0.0);
  const RollPitchYaw rpy;
  EXPECT_EQ(rpy_to_quat(rpy), Quaternion::identity());
}

bool all_finite(std::initializer_list<double> c) {
  for (const double x : c) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

// "Non-finite input propagates (NaN in, NaN out)" (normalize's and
// normalize3's docs): NaN anywhere makes every component NaN; an infinite
// component never gives a finite (silently wrong) direction.
// checks: quat.normalize_nan, vec.normalize3_nan
TEST(NonFiniteTest, NormalizePropagatesNonFinite) {
  for (std::size_t i = 0; i < 4; ++i) {
    const Quaternion n = normalize(quat_of(with4(kUnitish, i, kInf)));
    EXPECT_FALSE(all_finite({n.w, n.x, n.y, n.z})) << "component " << i;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const auto v = with3({3.0, -4.0, 12.0}, i, -kInf);
    const Vec3 n = normalize3(Vec3{v[0], v[1], v[2]});
    EXPECT_FALSE(all_finite({n.x, n.y, n.z})) << "component " << i;
  }
  for (std::size_t i = 0; i < 4; ++i) {
    const Quaternion n = normalize(quat_of(with4(kUnitish, i, kNaN)));
    for (const double c : {n.w, n.x, n.y, n.z}) EXPECT_TRUE(std::isnan(c)) << "component " << i;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const auto v = with3({3.0, -4.0, 12.0}, i, kNaN);
    const Vec3 n = normalize3(Vec3{v[0], v[1], v[2]});
    for (const double c : {n.x, n.y, n.z}) EXPECT_TRUE(std::isnan(c)) << "component " << i;
  }
}

// quat_integrate's q "need not be unit": one near DBL_MAX is normalized before
// the product (whose x = qw s + qx c would overflow here), so the answer is
// the unit q's, bit for bit.
// checks: kin.integrate_normalizes
TEST(QuatIntegrateTest, HugeQIsNormalizedFirst) {
  const Quaternion huge{1.7e308, 1.7e308, 0.0, 0.0};
  const Vec3 vel{1.0, 0.0, 0.0};
  const double scale = 1.5;
  const Quaternion got = quat_integrate(huge, vel, scale);
  EXPECT_EQ(got, quat_integrate(normalize(huge), vel, scale));
  for (const double c : {got.w, got.x, got.y, got.z}) EXPECT_TRUE(std::isfinite(c));
}

// checks: quat.default_identity
TEST(FrameTest, DefaultIsTheIdentity) {
  const std::vector<Frame> frames(1);  // value-initialized through Frame()
  const Frame& f = frames[0];
  EXPECT_EQ(f.rotation(), (Quaternion{1.0, 0.0, 0.0, 0.0}));
  EXPECT_EQ(f.translation(), (Vec3{0.0, 0.0, 0.0}));
  const Vec3 p{0.25, -0.5, 2.0};
  EXPECT_EQ(f.transform_point(p), p);
}

// checks: quat.dot
TEST(QuatDotTest, FourTermsInWxyzPairs) {
  // Distinct powers of two: every pairing of components gives another sum.
  EXPECT_EQ(quat_dot(Quaternion{1.0, 2.0, 4.0, 8.0}, Quaternion{16.0, 32.0, 64.0, -128.0}),
            16.0 + 64.0 + 256.0 - 1024.0);
}

// value() of a failed Result throws BadResultAccess carrying the error, on
// both overloads (the lvalue and the rvalue one).
// checks: result.bad_access_message, result.value_throws
TEST(ResultTest, ValueOfAFailedResultThrowsWithTheError) {
  const auto failed = normalize_checked(Quaternion{0.0, 0.0, 0.0, 0.0});
  ASSERT_FALSE(failed.ok());
  EXPECT_FALSE(static_cast<bool>(failed));
  const std::string message = failed.error().message;
  try {
    (void)failed.value();
    ADD_FAILURE() << "value() of a failed Result returned";
  } catch (const BadResultAccess& e) {
    EXPECT_EQ(e.code(), ErrorCode::kZeroNorm);
    EXPECT_EQ(std::string(e.what()), "transforms: value() of a failed Result: " + message);
  }
  auto moved = normalize3_checked(Vec3{kNaN, 1.0, 2.0});
  try {
    (void)std::move(moved).value();
    ADD_FAILURE() << "value() && of a failed Result returned";
  } catch (const BadResultAccess& e) { EXPECT_EQ(e.code(), ErrorCode::kNonFinite); }
  auto good = normalize3_checked(Vec3{0.0, 3.0, 4.0});
  EXPECT_EQ(std::move(good).value(), normalize3(Vec3{0.0, 3.0, 4.0}));
}

}  // namespace
}  // namespace transforms
