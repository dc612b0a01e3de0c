// Laws of the rotation mean (average.h): the mean of copies of one rotation
// is that rotation, the mean ignores each input's sign, and it commutes with
// a rotation applied to all inputs.
#include "harness/property.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "generators/all.h"
#include "transforms/average.h"

namespace transforms::properties {
namespace {

/// The generated sets have an eigenvalue gap of at least 0.54 of the total
/// weight (rotation_sets.h), so the eigenvector is accurate to a few eps /
/// 0.54 per component after Jacobi and a normalization: 32 eps.
constexpr double kMeanTol = 32 * kEps;

/// A common rotation c applied first: c q_i is ~1.5 eps off per component,
/// the mean of those ~kMeanTol, c times the mean another ~1.5 eps.
constexpr double kInvarianceTol = 2 * kMeanTol;

Quaternion mean_of(const RotationSet& set) { return quat_mean(set.rotations, set.weights); }

// Cannot catch a wrong mean of distinct rotations (the scipy oracle checks those).
TRANSFORMS_PROPERTY(QuatMean, OfCopiesIsThatRotation,
                    (const Quaternion& q, const RotationSet& set)) {
  // As many copies of q (signs and weights as in the set).
  std::vector<Quaternion> copies;
  for (const Quaternion& r : set.rotations) copies.push_back(r.w < 0.0 ? negated(q) : q);
  const Quaternion mean = quat_mean(copies, set.weights);
  REQUIRE_WITHIN("max |mean -+ q|", rotation_diff(mean, q), kMeanTol,
                 [&] { return "mean = " + quaternion_token(mean); });
}

// Cannot catch an error that does not depend on the signs.
// checks: mean.sign_insensitive
TRANSFORMS_PROPERTY(QuatMean, IgnoresSigns, (const RotationSet& set)) {
  // Exact: each q_i enters only through q_i q_i^T, and (-a)(-b) == a b bit for
  // bit, so flipping every sign gives the same matrix and the same answer.
  RotationSet flipped = set;
  for (Quaternion& q : flipped.rotations) q = negated(q);
  const Quaternion a = mean_of(set), b = mean_of(flipped);
  require(a == b, [&] {
    return "mean = " + quaternion_token(a) + " but with every sign flipped " + quaternion_token(b);
  });
}

// Cannot catch weights ignored (the scipy oracle's weighted cases do).
TRANSFORMS_PROPERTY(QuatMean, CommutesWithCommonRotation,
                    (const RotationSet& set, const Quaternion& c)) {
  RotationSet turned = set;
  for (Quaternion& q : turned.rotations) q = reference::hamilton(c, q);
  const Quaternion of_turned = mean_of(turned);
  const Quaternion turned_mean = reference::hamilton(c, mean_of(set));
  REQUIRE_WITHIN("max |mean(c q_i) -+ c mean(q_i)|", rotation_diff(of_turned, turned_mean),
                 kInvarianceTol, [&] {
                   return "mean(c q_i) = " + quaternion_token(of_turned) +
                          "\nc mean(q_i) = " + quaternion_token(turned_mean);
                 });
}

// --- the whole range of weights ---

/// 2^k with k drawn from a full-range scale, limited so that every scaled
/// weight of `set` stays normal and their sum finite: then scaling is exact.
double exact_power_of_two_scale(const RotationSet& set, double drawn) {
  int k = std::ilogb(std::fabs(drawn));
  double smallest = 1.0, largest = 1.0;  // all 1 without weights
  if (!set.weights.empty()) {
    smallest = 3.0;
    largest = 0.0;
    for (const double w : set.weights) {
      if (w > 0.0) smallest = std::fmin(smallest, w);
      largest = std::fmax(largest, w);
    }
  }
  const int low = std::numeric_limits<double>::min_exponent - std::ilogb(smallest);
  const int high = std::numeric_limits<double>::max_exponent - 5 - std::ilogb(largest);  // 8 of them
  return std::ldexp(1.0, std::clamp(k, low, high));
}

RotationSet with_weights(const RotationSet& set, double scale) {
  RotationSet scaled = set;
  if (scaled.weights.empty()) scaled.weights.assign(set.rotations.size(), 1.0);
  for (double& w : scaled.weights) w *= scale;
  return scaled;
}

// The doc: scaling every weight by a power of two changes nothing, bit for
// bit, from subnormal-sized to near-DBL_MAX weights (above 1e153 or below
// 1e-162 the solver once stopped before its first sweep). Cannot catch a
// mean wrong at every scale alike (the laws above).
// checks: mean.weight_scale
TRANSFORMS_PROPERTY(QuatMean, PowerOfTwoScaleOfTheWeightsChangesNothing,
                    (const RotationSet& set, const FullRangeScale& s)) {
  const double scale = exact_power_of_two_scale(set, s.s);
  const RotationSet scaled = with_weights(set, scale);
  const Quaternion a = mean_of(set), b = mean_of(scaled);
  require(a == b, [&] {
    return "weights times " + number_token(scale) + ": mean " + quaternion_token(b) +
           ", unscaled " + quaternion_token(a);
  });
}

/// Any other scale rounds each weight (relative eps), which moves A by
/// ~eps |A| and its top eigenvector by that over the gap (>= 0.54 of the
/// total weight for the generated sets): a few eps more than kMeanTol.
constexpr double kScaledMeanTol = 2 * kMeanTol;

// quat_mean_checked at any scale of the weights whose products stay finite
// and normal: still ok, still the same mean. Cannot catch a mean wrong at
// every scale alike.
TRANSFORMS_PROPERTY(QuatMeanChecked, AnyScaleOfTheWeightsIsTheSameMean,
                    (const RotationSet& set, const FullRangeScale& s)) {
  const double scale = std::fabs(s.s);
  const RotationSet scaled = with_weights(set, scale);
  // Outside the law's domain: a positive weight scaled to subnormal, zero or inf.
  for (const double w : scaled.weights) {
    if (w != 0.0 && !std::isnormal(w)) return;
  }
  for (std::size_t i = 0; i < set.weights.size(); ++i) {
    if (set.weights[i] > 0.0 && !(scaled.weights[i] > 0.0)) return;
  }
  if (set.weights.empty() && !std::isnormal(scale)) return;
  const Result<Quaternion> a = quat_mean_checked(set.rotations, set.weights);
  const Result<Quaternion> b = quat_mean_checked(scaled.rotations, scaled.weights);
  require(a.ok() && b.ok(), [&] {
    return "weights times " + number_token(scale) + ": " +
           (a.ok() ? b.error().message : a.error().message);
  });
  REQUIRE_WITHIN("max |mean(s w) -+ mean(w)|", rotation_diff(a.value(), b.value()), kScaledMeanTol,
                 [&] { return "weights times " + number_token(scale); });
}

}  // namespace
}  // namespace transforms::properties
