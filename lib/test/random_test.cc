#include "transforms/random.h"

#include <cmath>
#include <random>

#include "expect.h"

namespace transforms {
namespace {

// checks: random.unit_quaternion
TEST(RandomUnitQuaternionTest, UnitAndReplayable) {
  std::mt19937_64 a(7), b(7);
  for (int i = 0; i < 1000; ++i) {
    const Quaternion q = random_unit_quaternion(a);
    EXPECT_NEAR(quat_norm(q), 1.0, 4e-16);
    EXPECT_EQ(q, random_unit_quaternion(b));
  }
}

// checks: random.unit_quaternion
TEST(RandomUnitQuaternionTest, UniformOverRotations) {
  // Uniform over rotations means uniform on the 3-sphere, where each
  // component c has E[c] = 0 and E[c^4] = 3 / (4 * 6) = 1/8 (E[c^2] = 1/4
  // holds for any sampler symmetric in the four components, so it tells
  // nothing). Over kDraws draws the standard error of the mean of c is
  // sqrt(1/4 / n) = 1.6e-3 and of c^4 is sqrt((105/1920 - 1/64) / n) = 6.2e-4;
  // the bounds are 6 standard errors. A sampler that normalizes a uniform
  // cube instead gives E[w^4] ~ 0.107, outside by ~29 standard errors.
  constexpr int kDraws = 100000;
  constexpr double kMeanBound = 6 * 1.6e-3;
  constexpr double kFourthBound = 6 * 6.2e-4;
  std::mt19937_64 generator(12345);
  double sum[4] = {}, sum_fourth[4] = {};
  for (int i = 0; i < kDraws; ++i) {
    const auto c = to_wxyz(random_unit_quaternion(generator));
    for (std::size_t k = 0; k < 4; ++k) {
      sum[k] += c[k];
      sum_fourth[k] += c[k] * c[k] * c[k] * c[k];
    }
  }
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(sum[k] / kDraws, 0.0, kMeanBound) << "component " << k;
    EXPECT_NEAR(sum_fourth[k] / kDraws, 0.125, kFourthBound) << "component " << k;
  }
}

// The draws are pinned: seed 2024's first outputs, computed once and kept here
// (the header promises the same quaternions for a seed on every platform: only
// the generator's raw bits and our own arithmetic; the sin/cos/sqrt of the
// platform's libm may move the last bits, hence kUnitTol for the quaternions).
// checks: random.portable
TEST(RandomUnitQuaternionTest, SeedGivesPinnedQuaternions) {
  std::mt19937_64 generator(2024);
  testing::expect_near(random_unit_quaternion(generator),
                       Quaternion{-0x1.3ae5e71aba665p-4, -0x1.3225c61b3d073p-1,
                                  0x1.616892fcf20b3p-3, 0x1.8ed375b5fc2c6p-1},
                       testing::kUnitTol);
  testing::expect_near(random_unit_quaternion(generator),
                       Quaternion{0x1.78cd2c21ab938p-2, 0x1.041248f2938ddp-5, 0x1.a16d767bb0ebep-1,
                                  0x1.c8ae178205eb3p-2},
                       testing::kUnitTol);
}

// "From the generator's top 53 bits", exactly: seed 2024's first raw output
// is 11302035004393361974; its top 53 bits times 2^-53 is this double.
// checks: random.unit_interval
TEST(UniformUnitIntervalTest, TopFiftyThreeBitsExactly) {
  std::mt19937_64 raw(2024), generator(2024);
  ASSERT_EQ(raw(), 11302035004393361974u);
  EXPECT_EQ(uniform_unit_interval(generator), 0x1.39b1c9e957cb2p-1);
}

// checks: random.unit_interval
TEST(UniformUnitIntervalTest, InRange) {
  std::mt19937_64 generator(1);
  for (int i = 0; i < 10000; ++i) {
    const double u = uniform_unit_interval(generator);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

}  // namespace
}  // namespace transforms
