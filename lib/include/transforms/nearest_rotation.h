// A rotation from a matrix that is not quite one: the nearest rotation to a
// drifted or measured 3x3 matrix, and the checked conversion that refuses a
// matrix that is not a rotation instead of quietly returning something.
//
// Nearest means in the Frobenius norm: R minimising |M - R|_F over rotations
// (det R = +1), the orthogonal polar factor of M when det M > 0. It is found
// without an SVD, by Bar-Itzhack's method: |M - R(q)|_F^2 = |M|^2 + 3 -
// 2 q^T K q for a symmetric 4x4 K built from M's entries, so the best q is the
// eigenvector of K's largest eigenvalue (solved by our own Jacobi,
// detail/symmetric_eigen.h). If M has singular values s1 >= s2 >= s3 and
// det M > 0, K's eigenvalues are s1 + s2 + s3, s1 - s2 - s3, s2 - s1 - s3,
// s3 - s1 - s2: the gap that decides the answer is 2 (s2 + s3) (for det M < 0,
// 2 (s2 - s3)).
#pragma once

#include "transforms/quaternion.h"
#include "transforms/result.h"
#include "transforms/vector.h"

namespace transforms {

/// The unit quaternion (w >= 0) of the rotation nearest to M in the Frobenius
/// [promise: nearest.nearest_w_nonnegative] norm. Any finite M, entries
/// subnormal to DBL_MAX: s M has the nearest rotation of M for every s > 0 (bit
/// for bit when s is a power of two and no nonzero entry becomes subnormal),
/// since M is first scaled exactly to entries below 2. [promise: nearest.scale]
/// Accurate to ~eps |M| / (s2 + s3) (see above): for a matrix within 1e-3 of a
/// rotation, a few ulps. [promise: nearest.accuracy] If the nearest rotation is
/// not unique (s2 + s3 == 0, e.g. M = 0 or rank 1) one of them is returned,
/// deterministically; nearest_rotation_checked says so instead.
/// [promise: nearest.not_unique_deterministic] A NaN or an infinity anywhere in
/// M gives all four components NaN (use nearest_rotation_checked).
/// [promise: nearest.nan]
/// Error at most error_bound::kNearestRotation eps (accuracy.h; lib/results/accuracy.md).
Quaternion nearest_rotation_quat(const Mat3& m);

/// The same rotation as a matrix: quat_to_matrix(nearest_rotation_quat(M)),
/// all nine entries NaN for a non-finite M (and no Debug abort: the NaN
/// quaternion is this function's own answer, not a caller's). [promise: nearest.matrix]
/// Error at most error_bound::kNearestRotation eps (accuracy.h; lib/results/accuracy.md).
Mat3 nearest_rotation(const Mat3& m);

/// Below this relative gap, (s2 + s3) / |M|_F (see the top of this file), the
/// nearest rotation is not determined to better than ~eps / gap = 2e-8 and
/// nearest_rotation_checked reports kNotUnique. [promise: nearest.checked_gap]
inline constexpr double kNearestRotationMinGap = 1e-8;

/// nearest_rotation_quat, or an Error: kNonFinite, or kNotUnique if M is too
/// close to a matrix whose nearest rotation is not unique (relative gap below
/// kNearestRotationMinGap, which includes M = 0). The gap is relative, so the
/// answer is the same for every scale of M (a subnormal times I is the
/// identity). [promise: nearest.checked]
Result<Quaternion> nearest_rotation_checked(const Mat3& m);

/// matrix_to_quat for a matrix that may not be a rotation: an Error if any
/// entry is non-finite (kNonFinite), if R^T R differs from I by more than
/// kOrthonormalTolerance in some entry (kNotOrthonormal; use nearest_rotation
/// for such matrices), or if R is orthonormal with det R < 0 (kReflection).
/// Otherwise matrix_to_quat(R). [promise: m2q.checked]
Result<Quaternion> matrix_to_quat_checked(const Mat3& rotation);

}  // namespace transforms
