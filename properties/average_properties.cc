// Laws of the rotation mean (average.h): the mean of copies of one rotation
// is that rotation, the mean ignores each input's sign, and it commutes with
// a rotation applied to all inputs.
#include "harness/property.h"

#include <cmath>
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

}  // namespace
}  // namespace transforms::properties
