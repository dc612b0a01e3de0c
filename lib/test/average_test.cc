#include "transforms/average.h"

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "expect.h"

namespace transforms {
namespace {

// An eigenvector of a sum of a few outer products, normalized: a few ulps.
constexpr double kMeanTol = 16 * kUnitTol;

TEST(QuatMeanTest, OfIdenticalIsThatRotation) {
  const Quaternion q = normalize(Quaternion{0.3, -0.5, 0.7, 0.2});
  const std::vector<Quaternion> same(5, q);
  expect_near(quat_mean(same), canonical(q), kMeanTol);
}

// checks: mean.sign_insensitive, mean.no_weights_all_one
TEST(QuatMeanTest, SignInsensitive) {
  const std::vector<Quaternion> a{yaw_quaternion(0.2), yaw_quaternion(0.6)};
  const std::vector<Quaternion> b{quat_negate(yaw_quaternion(0.2)), yaw_quaternion(0.6)};
  expect_near(quat_mean(a), quat_mean(b), kMeanTol);
  expect_near(quat_mean(a), yaw_quaternion(0.4), kMeanTol);
}

// checks: mean.chordal
TEST(QuatMeanTest, WeightsPull) {
  const std::vector<Quaternion> q{yaw_quaternion(0.0), yaw_quaternion(1.0)};
  const std::vector<double> w{3.0, 1.0};
  // For two rotations about one axis the chordal mean maximises
  // 3 cos^2(t/2) + cos^2((1 - t)/2): tan(t) = sin(1) / (3 + cos(1)).
  const double t = std::atan2(std::sin(1.0), 3.0 + std::cos(1.0));
  expect_near(quat_mean(q, w), yaw_quaternion(t), kMeanTol);
}

// checks: mean.empty_is_identity
TEST(QuatMeanTest, EmptyIsIdentity) { EXPECT_EQ(quat_mean({}), Quaternion::identity()); }

// Weights of another length are refused, naming both lengths, not averaged
// against the wrong rotations (or read past the end).
// checks: mean.weight_length_throws
TEST(QuatMeanTest, WeightsOfAnotherLengthThrow) {
  const std::vector<Quaternion> q{yaw_quaternion(0.0), yaw_quaternion(1.0)};
  const std::vector<double> one{1.0};
  try {
    (void)quat_mean(q, one);
    FAIL() << "quat_mean accepted 1 weight for 2 rotations";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "transforms::quat_mean: weights has 1 elements but rotations has 2");
  }
}

// Weights are any non-negative numbers with a positive sum: below one each and
// in sum is fine, and tiny ones too (the uniqueness test is relative to the
// total weight, so scaling every weight changes nothing).
TEST(QuatMeanCheckedTest, SmallWeightsAreWeights) {
  const std::vector<Quaternion> q{yaw_quaternion(0.0), yaw_quaternion(pi / 2)};
  for (const double w : {0.25, 1e-5, 1e-12}) {
    const std::vector<double> weights{w, w};
    const auto mean = quat_mean_checked(q, weights);
    ASSERT_TRUE(mean) << "weights " << w << ": " << mean.error().message;
    expect_near(mean.value(), yaw_quaternion(pi / 4), kMeanTol);
  }
}

// A non-finite component anywhere is kNonFinite (not a unit-norm failure).
// checks: mean_checked.errors
TEST(QuatMeanCheckedTest, NonFiniteInAnyComponent) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 4; ++k) {
    std::array<double, 4> c{0.5, 0.5, 0.5, 0.5};
    c[static_cast<std::size_t>(k)] = nan;
    const std::vector<Quaternion> q{Quaternion::identity(), from_wxyz(c)};
    const auto mean = quat_mean_checked(q);
    ASSERT_FALSE(mean) << "component " << k;
    EXPECT_EQ(mean.error().code, ErrorCode::kNonFinite) << "component " << k;
  }
}

// checks: mean_checked.errors
TEST(QuatMeanCheckedTest, NamesTheProblem) {
  const std::vector<Quaternion> q{yaw_quaternion(0.0), yaw_quaternion(1.0)};
  EXPECT_EQ(quat_mean_checked({}).error().code, ErrorCode::kEmpty);
  const std::vector<double> one{1.0};
  EXPECT_EQ(quat_mean_checked(q, one).error().code, ErrorCode::kSizeMismatch);
  const std::vector<double> negative{1.0, -1.0};
  EXPECT_EQ(quat_mean_checked(q, negative).error().code, ErrorCode::kBadWeight);
  const std::vector<double> zero{0.0, 0.0};
  EXPECT_EQ(quat_mean_checked(q, zero).error().code, ErrorCode::kBadWeight);
  const std::vector<Quaternion> not_unit{Quaternion{2, 0, 0, 0}};
  EXPECT_EQ(quat_mean_checked(not_unit).error().code, ErrorCode::kNotUnit);
  const std::vector<Quaternion> nan{Quaternion{std::numeric_limits<double>::quiet_NaN(), 0, 0, 0}};
  EXPECT_EQ(quat_mean_checked(nan).error().code, ErrorCode::kNonFinite);
  // Identity and the half turn about z, equally weighted: every rotation about
  // z by an angle t has the same score cos^2(t/2) + sin^2(t/2).
  const std::vector<Quaternion> tie{Quaternion::identity(), yaw_quaternion(pi)};
  EXPECT_EQ(quat_mean_checked(tie).error().code, ErrorCode::kNotUnique);
  EXPECT_TRUE(quat_mean_checked(q).ok());
}

// The mean is invariant to scaling every weight: the solver's stopping test
// once overflowed above weights ~1e153 and underflowed below ~1e-162, and
// stopped before the first sweep (the identity, or kNotUnique from the
// checked variant; the total of {DBL_MAX, DBL_MAX} overflowed too).
// checks: mean.weight_scale
TEST(QuatMeanTest, ScalingTheWeightsChangesNothing) {
  const std::vector<Quaternion> q{yaw_quaternion(0.0), normalize(Quaternion{0.6, 0.3, -0.5, 0.2})};
  const std::vector<double> w{3.0, 1.0};
  const Quaternion expected = quat_mean(q, w);
  for (const double s : {std::numeric_limits<double>::denorm_min(), 1e-320, 1e-300, 1e-163, 1e155,
                         1e300, std::numeric_limits<double>::max() / 4}) {
    const std::vector<double> scaled{s * w[0], s * w[1]};
    expect_near(quat_mean(q, scaled), expected, kMeanTol);
    const auto checked = quat_mean_checked(q, scaled);
    ASSERT_TRUE(checked) << "scale " << s << ": " << checked.error().message;
    expect_near(checked.value(), expected, kMeanTol);
  }
}

TEST(QuatMeanCheckedTest, ExtremeWeightsAreWeights) {
  const std::vector<Quaternion> q{yaw_quaternion(0.0), yaw_quaternion(pi / 2)};
  const double big = std::numeric_limits<double>::max();
  const std::vector<double> largest{big, big};
  const auto mean = quat_mean_checked(q, largest);
  ASSERT_TRUE(mean) << mean.error().message;
  expect_near(mean.value(), yaw_quaternion(pi / 4), kMeanTol);
  // The smallest weight against zero: the first rotation alone.
  const std::vector<double> smallest{std::numeric_limits<double>::denorm_min(), 0.0};
  const auto first = quat_mean_checked(q, smallest);
  ASSERT_TRUE(first) << first.error().message;
  expect_near(first.value(), Quaternion::identity(), kMeanTol);
}

// A non-unit q counts as weight |q|^2 (the doc): 1e150 q is q, weighted 1e300.
// checks: mean.non_unit_weight
TEST(QuatMeanTest, LargeNonUnitQuaternionIsItsRotation) {
  const Quaternion q = normalize(Quaternion{0.3, -0.5, 0.7, 0.2});
  const std::vector<Quaternion> big{Quaternion{1e150 * q.w, 1e150 * q.x, 1e150 * q.y, 1e150 * q.z}};
  expect_near(quat_mean(big), canonical(q), kMeanTol);
}

// The mean has w >= 0 (the doc), whatever sign the eigenvector came out with:
// 300 seeded sets of 1 to 5 rotations, each drawn with either sign, weighted
// and not, through both entry points.
// checks: mean.w_nonnegative
TEST(QuatMeanTest, WIsNeverNegative) {
  std::mt19937_64 rng(20261222);
  for (int set = 0; set < 300; ++set) {
    std::vector<Quaternion> q;
    std::vector<double> w;
    for (int n = 0; n < 1 + set % 5; ++n) {
      q.push_back(random_unit_quaternion(rng));
      w.push_back(0.25 + uniform_unit_interval(rng));
    }
    const Quaternion plain = quat_mean(q), weighted = quat_mean(q, w);
    EXPECT_GE(plain.w, 0.0) << "set " << set;
    EXPECT_GE(weighted.w, 0.0) << "set " << set;
    const auto checked = quat_mean_checked(q, w);
    if (checked) { EXPECT_GE(checked.value().w, 0.0) << "set " << set; }
  }
  // A single rotation with w < 0 comes back as its antipode, exactly canonical.
  const Quaternion negative_w = normalize(Quaternion{-0.3, 0.5, -0.7, 0.2});
  const std::vector<Quaternion> one{negative_w};
  EXPECT_GE(quat_mean(one).w, 0.0);
}

// More weights than rotations are refused too, not the surplus ignored.
// checks: mean.weight_length_throws, mean_checked.errors, mean_checked.message
TEST(QuatMeanTest, SurplusWeightsAreRefused) {
  const std::vector<Quaternion> q{yaw_quaternion(0.0), yaw_quaternion(1.0)};
  const std::vector<double> three{1.0, 1.0, 1.0};
  try {
    (void)quat_mean(q, three);
    FAIL() << "quat_mean accepted 3 weights for 2 rotations";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "transforms::quat_mean: weights has 3 elements but rotations has 2");
  }
  EXPECT_TRUE(testing::is_error(quat_mean_checked(q, three), ErrorCode::kSizeMismatch,
                                "quat_mean_checked: 3 weights for 2 quaternions"));
  const std::vector<double> one{1.0};
  EXPECT_TRUE(testing::is_error(quat_mean_checked(q, one), ErrorCode::kSizeMismatch,
                                "quat_mean_checked: 1 weights for 2 quaternions"));
}

// Each message names the offending index and its value, word for word; the
// bad entry is never the first, so an index printed as 0 (or off by one) shows.
// checks: mean_checked.message, mean_checked.errors
TEST(QuatMeanCheckedTest, MessagesNameTheIndexAndTheValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Quaternion good = yaw_quaternion(0.5);
  const std::vector<Quaternion> non_finite{good, good, Quaternion{0.5, nan, 0.25, -0.125}};
  EXPECT_TRUE(testing::is_error(
      quat_mean_checked(non_finite), ErrorCode::kNonFinite,
      "quat_mean_checked: quaternion 2 [0.5, nan, 0.25, -0.125] has a non-finite component"));
  const std::vector<Quaternion> not_unit{good, Quaternion{2.0, 0.5, -0.25, 0.125}, good};
  EXPECT_TRUE(testing::is_error(
      quat_mean_checked(not_unit), ErrorCode::kNotUnit,
      "quat_mean_checked: quaternion 1 [2, 0.5, -0.25, 0.125] is not unit (| |q| - 1 | > 1e-9)"));
  const std::vector<Quaternion> three{good, good, good};
  const std::vector<double> negative{1.0, 2.0, -0.5};
  EXPECT_TRUE(
      testing::is_error(quat_mean_checked(three, negative), ErrorCode::kBadWeight,
                        "quat_mean_checked: weight 2 (-0.500000) is negative or not finite"));
  const std::vector<double> infinite{1.0, std::numeric_limits<double>::infinity(), 1.0};
  EXPECT_TRUE(testing::is_error(quat_mean_checked(three, infinite), ErrorCode::kBadWeight,
                                "quat_mean_checked: weight 1 (inf) is negative or not finite"));
  const std::vector<double> zeros{0.0, 0.0, 0.0};
  EXPECT_TRUE(testing::is_error(quat_mean_checked(three, zeros), ErrorCode::kBadWeight,
                                "quat_mean_checked: the weights sum to zero"));
  EXPECT_TRUE(testing::is_error(quat_mean_checked({}), ErrorCode::kEmpty,
                                "quat_mean_checked: no quaternions to average"));
  const std::vector<Quaternion> tie{Quaternion::identity(), yaw_quaternion(pi)};
  EXPECT_TRUE(testing::is_error(
      quat_mean_checked(tie), ErrorCode::kNotUnique,
      "quat_mean_checked: the mean is not unique (the two largest eigenvalues of sum w q q^T "
      "are within a relative 1e-8 of each other)"));
}

// A tie (identity and the half turn about z, equally weighted: every turn
// about z scores the same) still gives one of the candidates, and the same
// one, bit for bit, on every call.
// checks: mean.not_unique_deterministic
TEST(QuatMeanTest, ATieGivesOneCandidateDeterministically) {
  const std::vector<Quaternion> tie{Quaternion::identity(), yaw_quaternion(pi)};
  const Quaternion first = quat_mean(tie);
  EXPECT_EQ(quat_mean(tie), first);
  EXPECT_NEAR(quat_norm(first), 1.0, kMeanTol);
  EXPECT_NEAR(first.x, 0.0, kMeanTol);  // a turn about z
  EXPECT_NEAR(first.y, 0.0, kMeanTol);
}

}  // namespace
}  // namespace transforms
