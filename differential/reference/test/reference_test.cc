// The reference layer's own checks: the yardsticks and constructions every
// harness trusts, on cases whose answer is known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "transforms_reference/arithmetic.h"
#include "transforms_reference/hard_cases.h"
#include "transforms_reference/sampling.h"

namespace transforms::reference {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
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

}  // namespace
}  // namespace transforms::reference
