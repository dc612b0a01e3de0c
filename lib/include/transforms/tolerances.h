// Numeric thresholds used inside the library, each with its reason.
#pragma once

namespace transforms {

/// Below this norm a quaternion or vector counts as zero and cannot be
/// normalized. It is MuJoCo's mjMINVAL (1e-15), so that our normalize and
/// mju_normalize4 / mju_normalize3 make the same choice on the same input.
inline constexpr double kMinNorm = 1e-15;

/// How far |q| may stray from 1 before a function that requires a unit
/// quaternion rejects it (checked variants) or aborts (debug-build asserts).
/// A normalized quaternion is within a few ulps (~1e-16) of unit; a chain of
/// a million un-renormalized compositions drifts by ~1e6 * 2.2e-16 = 2.2e-10.
/// 1e-9 admits both and still rejects anything that is not meant to be unit.
inline constexpr double kUnitNormTolerance = 1e-9;

}  // namespace transforms
