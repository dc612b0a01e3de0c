// Numeric thresholds used inside the library, each with its reason.
#pragma once

namespace transforms {

/// Below this norm a quaternion or vector counts as zero and cannot be
/// normalized. It is MuJoCo's mjMINVAL (1e-15), so that our normalize and
/// mju_normalize4 / mju_normalize3 make the same choice on the same input. [promise: tol.min_norm]
inline constexpr double kMinNorm = 1e-15;

/// How far |q| may stray from 1 before a function that requires a unit
/// quaternion rejects it (checked variants) or aborts (debug-build asserts).
/// A normalized quaternion is within a few ulps (~1e-16) of unit; a chain of
/// a million un-renormalized compositions drifts by ~1e6 * 2.2e-16 = 2.2e-10.
/// 1e-9 admits both and still rejects anything that is not meant to be unit.
/// [promise: tol.unit_norm]
inline constexpr double kUnitNormTolerance = 1e-9;

/// How far R^T R may stray from I (largest entry of |R^T R - I|) before
/// matrix_to_quat_checked rejects R as not a rotation. A product of a few
/// rotation matrices, or quat_to_matrix of a unit quaternion, is orthonormal
/// to ~1e-15; a matrix that is off by 1e-6 is a sensor reading or a drifted
/// integration, and belongs to nearest_rotation, not to a conversion that
/// would silently absorb the error. 1e-9 is kUnitNormTolerance's choice again:
/// far above rounding, far below any real drift. [promise: tol.orthonormal]
inline constexpr double kOrthonormalTolerance = 1e-9;

/// Within this angle (radians) of an Euler sequence's singular middle angle
/// (0 or pi for proper sequences, +-pi/2 for Tait-Bryan) quat_to_euler reports
/// gimbal lock and sets one outer angle to 0. Below it the split between the
/// two outer angles is ill-conditioned: a 1e-16 change in q moves each of them
/// by ~1e-16 / (angle / 2), more than 1e-9 rad. It is scipy 1.10's threshold
/// (1e-7 rad), so that both choose the same representation on the same input.
/// [promise: tol.gimbal_lock]
inline constexpr double kGimbalLockAngle = 1e-7;

}  // namespace transforms
