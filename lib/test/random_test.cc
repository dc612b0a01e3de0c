#include "transforms/random.h"

#include <cmath>
#include <random>

#include "expect.h"

namespace transforms {
namespace {

TEST(RandomUnitQuaternionTest, UnitAndReplayable) {
  std::mt19937_64 a(7), b(7);
  for (int i = 0; i < 1000; ++i) {
    const Quaternion q = random_unit_quaternion(a);
    EXPECT_NEAR(quat_norm(q), 1.0, 4e-16);
    EXPECT_EQ(q, random_unit_quaternion(b));
  }
}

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
