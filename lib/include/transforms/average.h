// The mean of many rotations (scipy's Rotation.mean): the unit quaternion q
// maximising sum_i w_i (q . q_i)^2, i.e. the eigenvector of the largest
// eigenvalue of the 4x4 matrix A = sum_i w_i q_i q_i^T (Markley et al. 2007).
// It minimises sum_i w_i |R(q) - R(q_i)|_F^2, the chordal distance, so it is
// the rotation nearest to the weighted average of the matrices. [promise: mean.chordal] Each q_i
// enters only through q_i q_i^T: q_i and -q_i are the same input. [promise: mean.sign_insensitive]
// For
// rotations within a few degrees of each other it agrees with the geodesic
// (Karcher) mean to second order in their spread; for widely spread
// rotations it is its own, well-defined answer.
#pragma once

#include <span>

#include "transforms/quaternion.h"
#include "transforms/result.h"

namespace transforms {

/// The weighted mean rotation of unit quaternions (see above), with w >= 0.
/// [promise: mean.w_nonnegative] `weights` empty means all 1;
/// [promise: mean.no_weights_all_one] otherwise it has one non-negative weight
/// per quaternion: weights of another length throw std::invalid_argument naming
/// both lengths (as the batch functions do).
/// [promise: mean.weight_length_throws] Precondition: unit quaternions (a
/// non-unit q_i, |q_i| up to 1e150, counts as weight |q_i|^2 on its rotation),
/// weights non-negative; [promise: mean.non_unit_weight] checked by
/// quat_mean_checked, not here. Scaling every weight by one factor, subnormal
/// to DBL_MAX in the result, changes the mean only by rounding (by a power of
/// two: not at all). [promise: mean.weight_scale] No quaternions (or all
/// weights 0) gives the identity. [promise: mean.empty_is_identity] If the top
/// eigenvalue of A is not simple (e.g. two rotations a half turn apart, equally
/// weighted) the mean is not unique and one of the candidates is returned,
/// deterministically. [promise: mean.not_unique_deterministic]
/// Error at most error_bound::kQuatMean eps (accuracy.h; lib/results/accuracy.md).
Quaternion quat_mean(std::span<const Quaternion> rotations, std::span<const double> weights = {});

/// Below this relative gap between A's two largest eigenvalues (divided by
/// the total weight) quat_mean_checked reports kNotUnique: the mean is then
/// determined only to ~eps / gap = 2e-8 or worse. [promise: mean_checked.not_unique_gap]
inline constexpr double kMeanMinGap = 1e-8;

/// quat_mean, or an Error: kEmpty (no quaternions), kSizeMismatch (weights
/// given, of another length), kNonFinite, kNotUnit (a |q_i| off 1 by more than
/// kUnitNormTolerance), kBadWeight (a negative or non-finite weight, or all
/// zero), kNotUnique (relative eigenvalue gap below kMeanMinGap).
/// [promise: mean_checked.errors] The message names the offending index and its
/// value (the quaternion [w, x, y, z], or the weight), or both lengths
/// (kSizeMismatch). [promise: mean_checked.message]
Result<Quaternion> quat_mean_checked(std::span<const Quaternion> rotations,
                                     std::span<const double> weights = {});

}  // namespace transforms
