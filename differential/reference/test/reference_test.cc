// The reference layer's own checks: the yardsticks and constructions every
// harness trusts, on cases whose answer is known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <set>
#include <string>

#include "transforms_reference/arithmetic.h"
#include "transforms_reference/hard_cases.h"
#include "transforms_reference/sampling.h"

namespace transforms::reference {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = std::numbers::pi;
// A Shoemake draw is two square roots and four sines/cosines, each within an
// ulp, then summed in four squares: a few eps from unit norm.
constexpr double kDrawUnitRounding = 4 * kEps;
// safe_length: one division per component, a sum of three squares, a square
// root and a product, each rounding once.
constexpr double kSafeLengthRounding = 4 * kEps;

TEST(ReferenceHamilton, BasisUnitsMultiplyAsHamiltonWrote) {
  const Quaternion i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
  EXPECT_EQ(hamilton(i, j), k);                          // ij = k
  EXPECT_EQ(hamilton(j, i), negated(k));                 // ji = -k
  EXPECT_EQ(hamilton(k, k), (Quaternion{-1, 0, 0, 0}));  // k^2 = -1
  EXPECT_EQ(hamilton(conjugated(k), k), (Quaternion{1, 0, 0, 0}));
}

TEST(ReferenceMaxAbsDiff, ANaNInAnyComponentIsNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // A yardstick that skipped the NaN would report 0 and pass a broken result.
  EXPECT_TRUE(std::isnan(max_abs_diff(Vec3{1, 2, nan}, Vec3{1, 2, 3})));
  EXPECT_TRUE(std::isnan(max_abs_diff(Quaternion{1, 0, nan, 0}, Quaternion{1, 0, 0, 0})));
  Mat3 m;
  m(2, 2) = nan;
  EXPECT_TRUE(std::isnan(max_abs_diff(m, Mat3::identity())));
  EXPECT_EQ(max_abs_diff(Vec3{1, 2, 3}, Vec3{1, -2, 3}), 4.0);
}

TEST(ReferenceSafeLength, NeitherOverflowsNorUnderflows) {
  const double big = 1e200, tiny = 1e-200;
  EXPECT_NEAR(safe_length(Vec3{big, big, 0}) / (big * std::sqrt(2.0)), 1.0, kSafeLengthRounding);
  EXPECT_NEAR(safe_length(Quaternion{tiny, 0, 0, tiny}) / (tiny * std::sqrt(2.0)), 1.0,
              kSafeLengthRounding);
  EXPECT_EQ(safe_length(Vec3{0, 0, 0}), 0.0);
  EXPECT_TRUE(std::isinf(length(Vec3{big, big, 0})));  // why safe_length exists
}

TEST(ReferenceUnit, KeepsTheDirectionFromSubnormalToDblMax) {
  // The components below make |v| overflow (1e300), underflow to a subnormal
  // sum (1e-170), or be subnormal itself (4.9e-322 = 99 denorm_min); the
  // direction of (3, 4, 0) s is (0.6, 0.8, 0) for every s.
  const double dmin = std::numeric_limits<double>::denorm_min();
  for (const double s : {1e300, 1e-170, 100 * dmin, 1.0}) {
    const Vec3 u = unit(Vec3{3 * s, 4 * s, 0});
    EXPECT_NEAR(u.x, 0.6, kSafeLengthRounding) << s;
    EXPECT_NEAR(u.y, 0.8, kSafeLengthRounding) << s;
    const Quaternion q = unit(Quaternion{0, 0, 3 * s, -4 * s});
    EXPECT_NEAR(q.y, 0.6, kSafeLengthRounding) << s;
    EXPECT_NEAR(q.z, -0.8, kSafeLengthRounding) << s;
  }
  EXPECT_EQ(unit(Vec3{0, 0, 2}), (Vec3{0, 0, 1}));
}

TEST(ReferenceSampling, UniformRotationsAreUnitAndTakeBothSigns) {
  int negative_w = 0;
  constexpr int kSteps = 7;
  for (int a = 0; a < kSteps; ++a) {
    for (int b = 0; b < kSteps; ++b) {
      for (int c = 0; c < kSteps; ++c) {
        const Quaternion q =
            uniform_rotation((a + 0.5) / kSteps, (b + 0.5) / kSteps, (c + 0.5) / kSteps);
        EXPECT_NEAR(length(q), 1.0, kDrawUnitRounding);
        negative_w += q.w < 0.0 ? 1 : 0;
      }
    }
  }
  EXPECT_GT(negative_w, 0);
  EXPECT_LT(negative_w, kSteps * kSteps * kSteps);
  const Vec3 up = uniform_direction(1.0, 0.0);  // height 1: the north pole
  EXPECT_EQ(up, (Vec3{0, 0, 1}));
}

TEST(ReferenceHardCases, EveryFamilyHasItsOwnName) {
  std::set<std::string> names;
  for (int i = 0; i < kHardCaseCount; ++i) {
    const std::string name(to_string(static_cast<HardCase>(i)));
    EXPECT_NE(name, "unknown") << i;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kHardCaseCount));
  EXPECT_EQ(std::cos(kCosIsOneAngle), 1.0);
  EXPECT_LT(std::cos(kHalfCosIsOneAngle), 1.0);
  EXPECT_EQ(std::cos(0.5 * kHalfCosIsOneAngle), 1.0);
}

// ---- the hard-case draws ------------------------------------------------------------------

// The draws' tests feed them from a fixed seed (printed below): SplitMix64's
// top 53 bits as uniforms, a source independent of both harnesses'.
constexpr std::uint64_t kDrawSeed = 11;

class SplitMixUniforms final : public Uniforms {
 public:
  explicit SplitMixUniforms(std::uint64_t seed) : state_(seed) {
    std::printf("[ reference ] hard-case draws from SplitMix64 seed %llu\n",
                static_cast<unsigned long long>(seed));
  }
  double next() override {
    state_ += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1p-53;
  }

 private:
  std::uint64_t state_;
};

/// A source that always returns the same number.
class ConstantUniforms final : public Uniforms {
 public:
  explicit ConstantUniforms(double value) : value_(value) {}
  double next() override { return value_; }

 private:
  double value_;
};

// The angle of a unit quaternion in [0, pi], whichever its sign.
double angle_of(const Quaternion& q) { return 2.0 * std::atan2(length(q.vec()), std::fabs(q.w)); }

TEST(ReferenceUniforms, BelowStaysBelowNEvenAtTheTopUniform) {
  ConstantUniforms top(1.0 - 0x1p-53);
  EXPECT_EQ(top.below(3), 2U);
  // Where the product rounds up to n itself (n * (1 - 2^-53) within half an
  // ulp of n), the draw is clamped to n - 1.
  for (const std::size_t n : {std::size_t{1} << 53, (std::size_t{1} << 60) + 1, ~std::size_t{0}})
    EXPECT_LT(top.below(n), n) << n;
  ConstantUniforms bottom(0.0);
  EXPECT_EQ(bottom.below(7), 0U);
  EXPECT_EQ(bottom.sign(), 1.0);
}

TEST(ReferenceHardCases, EveryFamilysRotationsAndPairsAreUnit) {
  SplitMixUniforms u(kDrawSeed);
  for (int f = 0; f < kHardCaseCount; ++f) {
    const auto family = static_cast<HardCase>(f);
    for (int i = 0; i < 2000; ++i) {
      ASSERT_NEAR(length(draw_rotation(family, u)), 1.0, kDrawUnitRounding) << to_string(family);
      const auto [a, b] = draw_rotation_pair(family, u);
      ASSERT_NEAR(length(a), 1.0, kDrawUnitRounding) << to_string(family);
      // b is a product of two draws: its rounding and theirs.
      ASSERT_NEAR(length(b), 1.0, 3 * kDrawUnitRounding) << to_string(family);
    }
  }
}

// Where the two harnesses once drew tiny_angle differently (properties: only
// kTinyAngles; differential: log-uniform 1e-18 .. 1e-3), the one draw has both.
TEST(ReferenceHardCases, TinyAngleHasTheFixedAnglesAndEveryDecade) {
  SplitMixUniforms u(kDrawSeed);
  std::set<double> fixed_seen;
  bool below_1e_15 = false, above_1e_4 = false, negative_w = false;
  for (int i = 0; i < 4000; ++i) {
    const Quaternion q = draw_rotation(HardCase::kTinyAngle, u);
    const double a = angle_of(q);
    ASSERT_LE(a, 1e-3 * (1 + 4 * kEps));
    for (const double t : kTinyAngles)
      if (std::fabs(a - t) <= 1e-6 * t) fixed_seen.insert(t);
    below_1e_15 |= a < 1e-15;
    above_1e_4 |= a > 1e-4;
    negative_w |= q.w < 0.0;
  }
  EXPECT_EQ(fixed_seen.size(), kTinyAngles.size());
  EXPECT_TRUE(below_1e_15);
  EXPECT_TRUE(above_1e_4);
  EXPECT_TRUE(negative_w);
}

// near_pi, likewise: the properties' offsets (1e-8, 1e-9, within 1e-12 ..
// 1e-8) and the differential's (1e-15 .. 1e-2, exact half turns, near a full turn).
TEST(ReferenceHardCases, NearPiHasBothHarnessesOffsets) {
  SplitMixUniforms u(kDrawSeed);
  int exact_half = 0, near_full = 0, offset_1e_9 = 0, below_1e_13 = 0, above_1e_3 = 0, between = 0,
      coordinate_axis = 0;
  for (int i = 0; i < 4000; ++i) {
    const Quaternion q = draw_rotation(HardCase::kNearPi, u);
    if (q.w == 0.0) {
      ++exact_half;
      continue;
    }
    if (std::fabs(q.w) > 0.99) {  // near a full turn: w ~ -1, never negated
      EXPECT_LT(q.w, 0.0);
      ++near_full;
      continue;
    }
    const double off = kPi - angle_of(q);
    ASSERT_GE(off, 0.0);
    ASSERT_LE(off, 1e-2 * (1 + 1e-6));
    offset_1e_9 += std::fabs(off - 1e-9) <= 1e-15;
    below_1e_13 += off < 1e-13;
    above_1e_3 += off > 1e-3;
    between += off > 1e-12 && off < 1e-8;
    const Vec3 v = q.vec();
    coordinate_axis += (v.x == 0.0) + (v.y == 0.0) + (v.z == 0.0) == 2;
  }
  for (const int n :
       {exact_half, near_full, offset_1e_9, below_1e_13, above_1e_3, between, coordinate_axis})
    EXPECT_GT(n, 0);
}

TEST(ReferenceHardCases, IdentityAndAntipodalKeepTheirSign) {
  SplitMixUniforms u(kDrawSeed);
  bool minus_one = false, signed_zero = false;
  for (int i = 0; i < 1000; ++i) {
    const Quaternion q = draw_rotation(HardCase::kIdentity, u);
    ASSERT_EQ(std::fabs(q.w), 1.0);
    ASSERT_EQ(length(q.vec()), 0.0);
    minus_one |= q.w == -1.0;
    signed_zero |= std::signbit(q.x);
    ASSERT_LE(draw_rotation(HardCase::kAntipodal, u).w, 0.0);
  }
  EXPECT_TRUE(minus_one);
  EXPECT_TRUE(signed_zero);
}

}  // namespace
}  // namespace transforms::reference
