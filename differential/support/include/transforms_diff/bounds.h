// The agreement bounds, each with its reason. A comparison states the "scale"
// of each input (the length its error is proportional to: |v| for a rotated
// vector, max(|p|, |t|) for a transformed point, |a| |b| for a product, 1 for
// a unit-quaternion result) and passes if, for every sample,
//
//   max_i |ours_i - oracle_i|  <=  bound.allowed(scale)
//
// where allowed(scale) is
//   absolute                   for tiny_scale <= scale <= unit_scale
//   relative * scale + slack   above unit_scale (large inputs), and below
//                              tiny_scale (tiny inputs: an absolute 1e-14 would
//                              accept anything there, and every operation
//                              compared on tiny inputs is homogeneous, so its
//                              rounding error shrinks with its input).
// A bound looser than the default is a named constant next to its comparison,
// with the region and the reason.
#pragma once

#include <limits>

#include "transforms/accuracy.h"

namespace transforms::diff {

/// "Unit scale": vectors and translations up to this length (issue #4).
inline constexpr double kUnitScale = 10.0;

/// The bound on unit-scale inputs: far above rounding (a few ulps of a
/// result of size 10 is ~1e-15), far below any real bug (a wrong sign or a
/// swapped component is O(1)).
inline constexpr double kAbsoluteBound = 1e-14;

/// Relative bound for inputs beyond unit scale and for tiny ones: 2e-15 is
/// 9 eps (eps = 2.2e-16) of the scale. Where ours and the oracle compute the
/// same value by different formulas (the sandwich against two cross products,
/// R^T (p - t) against R^T p - R^T t, Eigen's own algorithms), each rounds
/// about 4 eps of the scale per component, and their difference was measured
/// at up to 4.8 eps in 1e6 samples; 4.5 eps (1e-15, which would have made the
/// bound continuous at kUnitScale) failed there. 9 eps leaves room for seeds
/// not yet tried and still trips on anything that is not rounding.
inline constexpr double kRelativeBound = 2e-15;

// The relative bound covers our certified error on the sandwich and the
// rotations built on it (error_bound::kRotateVector, lib/results/accuracy.md):
// a comparison cannot fail on an error the bound allows us, the oracle's own
// error apart.
static_assert(kRelativeBound >= transforms::error_bound::kRotateVector *
                                    std::numeric_limits<double>::epsilon());

/// Below this scale the relative bound applies (see above).
inline constexpr double kTinyScale = 1e-3;

/// Results in the subnormal range keep only an absolute granularity of
/// denorm_min; allow a few of those on top of the relative bound.
inline constexpr double kSubnormalSlack = 64 * std::numeric_limits<double>::denorm_min();

struct Bound {
  double absolute = kAbsoluteBound;
  double relative = kRelativeBound;
  double unit_scale = kUnitScale;
  double tiny_scale = kTinyScale;

  /// The largest max-norm error accepted for an input of this scale.
  constexpr double allowed(double scale) const {
    if (scale > unit_scale || scale < tiny_scale) return relative * scale + kSubnormalSlack;
    return absolute;
  }
};

/// The default bound of every comparison.
inline constexpr Bound kDefaultBound{};

/// For comparisons of two *different* formulas whose output can be up to 10
/// (or 20, through a frame) long: relative from scale 5 up, where it meets the
/// absolute bound (kAbsoluteBound / kRelativeBound = 5), so up to 2e-14 is
/// allowed at scale 10. Why: at a component of size 8 .. 16 an ulp is 1.8e-15
/// and 1e-14 is 5.6 of them, while two different roundings of the same value
/// have been seen 5 ulps apart (Eigen's q * v against ours: 8.9e-15 at
/// |v| = 9.96, seed 0, 1e6 samples). Bit-identical comparisons keep the default.
inline constexpr Bound kDifferentFormulaBound{.unit_scale = kAbsoluteBound / kRelativeBound};

}  // namespace transforms::diff
