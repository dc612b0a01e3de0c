// Checks of the generators themselves: that they draw what their comments
// promise (unit, uniform over rotations, the fixed share of hard cases),
// that shrinking ends at plain values, and that every token reads back bit
// for bit. A generator that silently stopped producing its hard cases would
// leave every law above it passing for the wrong reason.
//
// These use no toolkit function, only its types, so a mutant toolkit does
// not change their outcome.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "generators/all.h"
#include "generators/numbers.h"

namespace transforms::properties {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr std::uint64_t kSeed = 7;

template <class T>
std::vector<T> draw(const rc::Gen<T>& gen, int count, std::uint64_t seed = kSeed) {
  rc::Random random(seed);
  std::vector<T> out;
  for (int i = 0; i < count; ++i) out.push_back(gen(random.split(), 0).value());
  return out;
}

/// Shrinks like RapidCheck does: adopt the first shrink that still "fails"
/// (satisfies `fails`), until none does.
template <class T>
T shrink(rc::Shrinkable<T> s, const std::function<bool(const T&)>& fails) {
  while (true) {
    bool adopted = false;
    auto shrinks = s.shrinks();
    while (auto next = shrinks.next()) {
      if (fails(next->value())) {
        s = *next;
        adopted = true;
        break;
      }
    }
    if (!adopted) return s.value();
  }
}

template <class T>
rc::Shrinkable<T> first_draw_where(const rc::Gen<T>& gen,
                                   const std::function<bool(const T&)>& accept,
                                   std::uint64_t seed = kSeed) {
  rc::Random random(seed);
  while (true) {
    rc::Shrinkable<T> s = gen(random.split(), 0);
    if (accept(s.value())) return s;
  }
}

double degrees_of(const Quaternion& q) { return axis_angle_of(q).radians / kRadiansPerDegree; }

// ---- hard-case constants ----------------------------------------------------------------

TEST(HardAngles, CosIsOneAngleIsWhereTheCosineStopsRoundingToOne) {
  EXPECT_EQ(std::cos(kCosIsOneAngle), 1.0);
  EXPECT_LT(std::cos(1.06e-8), 1.0);
  EXPECT_EQ(std::cos(1e-8), 1.0);
}

TEST(HardAngles, HalfCosIsOneAngleHasWExactlyOne) {
  EXPECT_LT(std::cos(kHalfCosIsOneAngle), 1.0);
  EXPECT_EQ(turn(Vec3{1.0, 0.0, 0.0}, kHalfCosIsOneAngle).w, 1.0);
}

// ---- rotations: unit, uniform, and the hard cases ------------------------------------------

TEST(UnitQuaternions, AreUnitToAFewUlps) {
  for (const Quaternion& q : draw(unit_quaternions(), 50000)) {
    ASSERT_LE(std::fabs(length(q) - 1.0), 4 * kEps) << quaternion_token(q);
  }
}

TEST(UniformRotation, IsHaarDistributed) {
  // Under the Haar measure the rotation angle t has density (1 - cos t) / pi,
  // so P(t <= a) = (a - sin a) / pi; an axis-angle draw with uniform angle
  // would give a / pi instead. Each of w, x, y, z has E[c^2] = 1/4.
  rc::Random random(kSeed);
  constexpr int kCount = 200000;
  int below_90 = 0;
  int below_120 = 0;
  double w2 = 0.0;
  double z2 = 0.0;
  for (int i = 0; i < kCount; ++i) {
    Bits bits(random.split());
    const Quaternion q = uniform_rotation(bits);
    const double degrees = degrees_of(q);
    below_90 += degrees <= 90.0;
    below_120 += degrees <= 120.0;
    w2 += q.w * q.w;
    z2 += q.z * q.z;
  }
  // Four standard deviations of a proportion near 0.3 over 200000 draws ~ 0.004.
  EXPECT_NEAR(below_90 / double{kCount}, (0.5 * kPi - 1.0) / kPi, 0.004);
  EXPECT_NEAR(below_120 / double{kCount}, (2.0 * kPi / 3.0 - std::sin(2.0 * kPi / 3.0)) / kPi,
              0.004);
  EXPECT_NEAR(w2 / kCount, 0.25, 0.004);
  EXPECT_NEAR(z2 / kCount, 0.25, 0.004);
}

TEST(UnitQuaternions, MixInEveryHardCaseAtItsShare) {
  constexpr int kCount = 100000;
  int identity = 0, minus_identity = 0, half_turn = 0, quarter_turn = 0, tiny = 0, cos_is_one = 0,
      near_half_turn = 0, subnormal = 0, negative_form = 0;
  for (const Quaternion& q : draw(unit_quaternions(), kCount)) {
    const double angle = axis_angle_of(q).radians;
    identity += q == Quaternion::identity();
    minus_identity += q == Quaternion{-1.0, 0.0, 0.0, 0.0};
    half_turn += q.w == 0.0;
    quarter_turn += std::fabs(q.w) == std::sqrt(0.5) && axis_level(q.vec()) == 0;
    tiny += angle > 0.0 && angle < 1e-7;
    cos_is_one += angle > 0.0 && std::cos(angle) == 1.0;
    near_half_turn += q.w != 0.0 && std::fabs(angle - kPi) <= 1.01e-8;
    for (double c : {q.w, q.x, q.y, q.z})
      subnormal += c != 0.0 && std::fabs(c) < std::numeric_limits<double>::min();
    negative_form += is_negative_form(q);
  }
  const auto share = [&](int n) { return n / double{kCount}; };
  // Expected shares from kRotationKindPercent and the families' draws
  // (reference::draw_rotation; the kinds overlap a little, counted below).
  // Four standard deviations of a share near 0.09 over 100000 draws ~ 0.0036.
  const auto percent = [](RotationKind kind) {
    for (std::size_t i = 0; i < kRotationKinds.size(); ++i)
      if (kRotationKinds[i] == kind) return kRotationKindPercent[i] / 100.0;
    return 0.0;
  };
  const double p_identity = percent(RotationKind::kIdentity);
  const double p_tiny = percent(RotationKind::kTinyAngle);
  const double p_near_pi = percent(RotationKind::kNearPi);
  const double p_small = percent(RotationKind::kSmallComponent);
  const double p_log = percent(RotationKind::kLogUniformAngle);
  // small_component: the small one is w a quarter of the time; 2 of the 9
  // kSmallComponents are zeros, 3 subnormal.
  const double small_w_zero = p_small * 0.25 * 2.0 / 9.0;
  const double small_w_tiny = p_small * 0.25 * 7.0 / 9.0;
  // identity: three quarters [1, 0, 0, 0] (or with signed zeros), a quarter -1.
  EXPECT_NEAR(share(identity), 0.75 * p_identity, 0.004);
  EXPECT_NEAR(share(minus_identity), percent(RotationKind::kNegativeIdentity) + 0.25 * p_identity,
              0.004);
  // Both half-turn kinds, near_pi's exact half turns (1/8), small_component's zero w.
  EXPECT_NEAR(share(half_turn),
              percent(RotationKind::kHalfTurnAxis) + percent(RotationKind::kHalfTurnSkew) +
                  p_near_pi / 8.0 + small_w_zero,
              0.004);
  EXPECT_NEAR(share(quarter_turn), percent(RotationKind::kQuarterTurn), 0.004);
  // tiny_angle: half kTinyAngles, half log-uniform on 1e-18 .. 1e-3 (11 of its
  // 15 decades below 1e-7); log_uniform_angle's 5 of 12.5 decades; near_pi's
  // near full turns (1/8), 1e-15 .. 1e-2 short of 2 pi (8 of 13 decades).
  EXPECT_NEAR(share(tiny),
              p_tiny * (0.5 + 0.5 * 11.0 / 15.0) + p_log * 5.0 / (12.0 + std::log10(kPi)) +
                  p_near_pi / 8.0 * 8.0 / 13.0,
              0.004);
  EXPECT_GT(share(cos_is_one), 0.03);  // 1e-8, 1e-12, kCosIsOneAngle at least
  // near_pi's turns near a half turn (6/8): kNearPiOffsets (a third), else
  // log-uniform on 1e-15 .. 1e-2 (within 1.01e-8 for 7.004 of 13 decades); and
  // small_component with w set tiny.
  EXPECT_NEAR(share(near_half_turn),
              p_near_pi * 0.75 * (1.0 / 3.0 + 2.0 / 3.0 * (std::log10(1.01e-8) + 15.0) / 13.0) +
                  small_w_tiny,
              0.004);
  EXPECT_NEAR(share(subnormal), p_small * 3.0 / 9.0, 0.004);
  // q and -q equally often but for the identity kinds (-1 counted), near_pi's
  // near full turns (always w < 0) and uniform (either sign, evenly).
  const double fixed_sign = p_identity + percent(RotationKind::kNegativeIdentity) + p_near_pi / 8.0;
  EXPECT_NEAR(share(negative_form),
              0.5 * (1.0 - fixed_sign) + percent(RotationKind::kNegativeIdentity) +
                  0.25 * p_identity + p_near_pi / 8.0,
              0.01);
}

TEST(RotationPairs, IncludeEveryRelation) {
  int antipodal = 0, equal = 0, half_turn_apart = 0;
  for (const RotationPair& p : draw(rotation_pairs(), 20000)) {
    antipodal += p.b == negated(p.a);
    equal += p.b == p.a;
    half_turn_apart +=
        std::fabs(hamilton(Quaternion{p.a.w, -p.a.x, -p.a.y, -p.a.z}, p.b).w) < 1e-15;
  }
  EXPECT_NEAR(antipodal / 20000.0, 0.08, 0.012);
  EXPECT_NEAR(equal / 20000.0, 0.08, 0.012);
  EXPECT_GT(half_turn_apart / 20000.0, 0.06);
}

TEST(Vectors, SpanEveryScaleFromMicroToMega) {
  int zero = 0;
  int decades[13] = {};
  for (const Vec3& v : draw(vectors(), 50000)) {
    const double n = length(v);
    if (n == 0.0) {
      ++zero;
      continue;
    }
    ASSERT_GE(n, 1e-6 * (1 - 1e-12)) << vector_token(v);
    ASSERT_LE(n, 1e6 * std::sqrt(3.0) * (1 + 1e-12)) << vector_token(v);
    ++decades[std::min(12, static_cast<int>(std::floor(std::log10(n) + 6.0)))];
  }
  EXPECT_GT(zero, 50000 * 0.05);
  for (int d = 0; d < 12; ++d) EXPECT_GT(decades[d], 50000 * 0.03) << "decade 1e" << d - 6;
}

// Issue 15: the full-range draws reach both ends of the double range, every
// one of the decades 1e-320 .. 1e300 of |v| and of its largest component, and
// the shares stated in full_range_vec3.h (zero components, subnormal ones).
TEST(FullRange, VectorsSpanSubnormalTo1e300) {
  constexpr int kDraws = 50000;
  int zero_components = 0, subnormal_components = 0, beyond_plain_norm = 0;
  std::set<int> decades;
  for (const FullRangeVec3& f : draw(full_range_vectors(), kDraws)) {
    ASSERT_TRUE(is_full_range_input(f.v)) << vector_token(f.v);
    for (const double c : components(f.v)) {
      zero_components += c == 0.0;
      subnormal_components += std::fpclassify(c) == FP_SUBNORMAL;
    }
    const double n = safe_length(f.v);
    if (n > 0.0) decades.insert(static_cast<int>(std::floor(std::log10(n))));
    // Where sqrt(x^2 + y^2 + z^2) overflows or underflows: what issue 15 is about.
    beyond_plain_norm += n > 1.4e154 || (n > 0.0 && n < 1.5e-154);
  }
  for (int d = -323; d < 300; ++d) EXPECT_EQ(decades.count(d), 1U) << "decade 1e" << d;
  // A component is zero for 10% (drawn zero, or all three zero with the
  // magnitude of the quarter drawn along one direction), subnormal for 12%
  // (less the few that round to zero along a direction).
  EXPECT_NEAR(zero_components / (3.0 * kDraws), 0.10, 0.02);
  EXPECT_NEAR(subnormal_components / (3.0 * kDraws), 0.12, 0.02);
  EXPECT_GT(beyond_plain_norm, kDraws / 3);
}

TEST(FullRange, TinyRotationVectorsReachSubnormalAngles) {
  double smallest = 1.0;
  for (const TinyRotationVector& t : draw(tiny_rotation_vectors(), 20000)) {
    const double a = safe_length(t.r);
    ASSERT_TRUE(is_tiny_angle(a)) << vector_token(t.r);
    smallest = std::min(smallest, a);
  }
  EXPECT_LT(smallest, 1e-310);
}

TEST(BadInputs, AreBadAndUsableInputsAreUsable) {
  for (const BadQuaternion& b : draw(bad_quaternions(), 5000))
    ASSERT_TRUE(is_bad_input(b.q)) << quaternion_token(b.q);
  for (const UsableQuaternion& u : draw(usable_quaternions(), 5000))
    ASSERT_TRUE(is_usable_input(u.q));
  for (const TinyQuaternion& t : draw(tiny_quaternions(), 5000)) ASSERT_TRUE(is_tiny_input(t.q));
  int non_finite = 0;
  for (const BadVec3& b : draw(bad_vectors(), 5000)) non_finite += !all_finite(b.v);
  EXPECT_NEAR(non_finite / 5000.0, 0.6, 0.05);
}

// ---- shrinking ends at plain values -------------------------------------------------------

TEST(Shrinking, AnyTurnOfTenDegreesOrMoreShrinksToAQuarterTurnAboutAnAxis) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto start = first_draw_where<Quaternion>(
        unit_quaternions(),
        [](const Quaternion& q) {
          return degrees_of(q) > 10.0 && axis_level(axis_angle_of(q).axis) == 2;
        },
        seed);
    const Quaternion end =
        shrink<Quaternion>(start, [](const Quaternion& q) { return degrees_of(q) >= 10.0; });
    const AxisAngle aa = axis_angle_of(end);
    EXPECT_EQ(axis_level(aa.axis), 0) << describe_rotation(end);
    EXPECT_FALSE(points_negative(aa.axis)) << describe_rotation(end);
    EXPECT_FALSE(aa.negative) << describe_rotation(end);
    EXPECT_EQ(describe_angle(aa.radians), "90 deg") << quaternion_token(end);
  }
}

TEST(Shrinking, ANearHalfTurnThatMustStayNearShrinksToAHalfTurn) {
  const auto start = first_draw_where<Quaternion>(unit_quaternions(), [](const Quaternion& q) {
    return q.w != 0.0 && std::fabs(axis_angle_of(q).radians - kPi) < 1e-6;
  });
  const Quaternion end = shrink<Quaternion>(
      start, [](const Quaternion& q) { return std::fabs(axis_angle_of(q).radians - kPi) < 1e-6; });
  EXPECT_EQ(end.w, 0.0) << quaternion_token(end);
  EXPECT_EQ(axis_level(end.vec()), 0) << quaternion_token(end);
}

TEST(Shrinking, AFailureThatNeedsNegativeWShrinksToMinusIdentity) {
  const auto start = first_draw_where<Quaternion>(unit_quaternions(),
                                                  [](const Quaternion& q) { return q.w < -0.1; });
  const Quaternion end = shrink<Quaternion>(start, [](const Quaternion& q) { return q.w < 0.0; });
  EXPECT_EQ(end, (Quaternion{-1.0, 0.0, 0.0, 0.0})) << quaternion_token(end);
}

TEST(Shrinking, AnyLongVectorShrinksToAUnitAxis) {
  const auto start =
      first_draw_where<Vec3>(vectors(), [](const Vec3& v) { return length(v) > 10.0; });
  const Vec3 end = shrink<Vec3>(start, [](const Vec3& v) { return length(v) >= 1.0; });
  EXPECT_EQ(vector_plainness(end), 1) << vector_token(end);
  EXPECT_EQ(length(end), 1.0) << vector_token(end);
}

TEST(Shrinking, AnAntipodalPairStaysAntipodalAndShrinksToTheIdentity) {
  const auto start = first_draw_where<RotationPair>(
      rotation_pairs(), [](const RotationPair& p) { return p.b == negated(p.a) && p.a.w != 1.0; });
  const RotationPair end =
      shrink<RotationPair>(start, [](const RotationPair& p) { return p.b == negated(p.a); });
  EXPECT_EQ(end.a, Quaternion::identity()) << Text<RotationPair>::token(end);
  EXPECT_EQ(end.b, (Quaternion{-1.0, 0.0, 0.0, 0.0})) << Text<RotationPair>::token(end);
}

TEST(Shrinking, AYawBeyondFiftyDegreesShrinksToNinety) {
  const auto start =
      first_draw_where<Yaw>(yaws(), [](const Yaw& y) { return std::fabs(y.degrees) > 60.0; });
  const Yaw end = shrink<Yaw>(start, [](const Yaw& y) { return std::fabs(y.degrees) > 50.0; });
  EXPECT_EQ(end.degrees, 90.0);
}

TEST(Shrinking, NumbersShrinkToFewerDigits) {
  EXPECT_EQ(round_significant(0.123456, 1), 0.1);
  EXPECT_EQ(round_significant(-374512.7, 2), -370000.0);
  EXPECT_EQ(plainness(0.0), 0);
  EXPECT_EQ(plainness(1.0), 1);
  EXPECT_LT(plainness(3e-6), plainness(0.25));
  for (double v : {0.7071067811865476, -12345.678, 3.3e-300, 1e6}) {
    for (double c : plainer_numbers(v, [](double) { return true; }))
      EXPECT_LT(plainness(c), plainness(v)) << c;
  }
}

// ---- tokens read back bit for bit ------------------------------------------------------------

template <class T>
void expect_round_trip(const rc::Gen<T>& gen) {
  for (const T& value : draw(gen, 3000)) {
    const std::string token = Text<T>::token(value);
    Reader in(token);
    T back;
    ASSERT_NO_THROW(back = Text<T>::read(in)) << token;
    EXPECT_TRUE(in.at_end()) << token;
    EXPECT_EQ(Text<T>::token(back), token);
  }
}

TEST(Tokens, ReadBackBitForBit) {
  expect_round_trip(unit_quaternions());
  expect_round_trip(vectors());
  expect_round_trip(rotation_vectors());
  expect_round_trip(axes());
  expect_round_trip(yaws());
  expect_round_trip(rotation_pairs());
  expect_round_trip(yaw_frames());
  expect_round_trip(fractions());
  expect_round_trip(time_steps());
  expect_round_trip(any_quaternions());
  expect_round_trip(usable_quaternions());
  expect_round_trip(tiny_quaternions());
  expect_round_trip(bad_quaternions());
  expect_round_trip(usable_vectors());
  expect_round_trip(bad_vectors());
  expect_round_trip(non_finite_vectors());
  expect_round_trip(bad_frame_inputs());
  expect_round_trip(usable_frame_inputs());
  expect_round_trip(near_rotation_matrices());
  expect_round_trip(full_range_vectors());
  expect_round_trip(full_range_quaternions());
  expect_round_trip(full_range_scales());
  expect_round_trip(tiny_rotation_vectors());
}

template <class T>
void expect_rejected(const std::string& token) {
  Reader in(token);
  EXPECT_THROW(Text<T>::read(in), ParseError) << token;
}

TEST(Tokens, RejectValuesOutsideTheirDomain) {
  expect_rejected<Quaternion>("[2, 0, 0, 0]");  // not unit
  expect_rejected<Quaternion>("[1, 0, 0");      // unfinished
  expect_rejected<Vec3>("(nan, 0, 0)");
  expect_rejected<RotationVector>("(4, 0, 0)");  // longer than pi
  expect_rejected<Fraction>("1.5");
  expect_rejected<Yaw>("90");  // no unit
  expect_rejected<BadQuaternion>("[1, 0, 0, 0]");
  expect_rejected<UsableQuaternion>("[1e-300, 0, 0, 0]");
  expect_rejected<BadFrameInput>("{[1, 0, 0, 0], (0, 0, 0)}");
  expect_rejected<FullRangeVec3>("(1e305, 0, 0)");  // beyond 1e300
  expect_rejected<FullRangeQuaternion>("[inf, 0, 0, 0]");
  expect_rejected<FullRangeScale>("0");
  expect_rejected<TinyRotationVector>("(0.01, 0, 0)");  // beyond 1e-3
}

}  // namespace
}  // namespace transforms::properties
