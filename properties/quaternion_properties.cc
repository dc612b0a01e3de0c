// Laws of the quaternion unit (quaternion.h): the Hamilton product, the
// conjugate, normalization and its checked twin, the canonical sign.
//
// Generated rotations are unit to within kUnitInputErr (harness/laws.h, with
// the Hamilton product's and the sandwich's errors); every tolerance below
// starts from that.
#include <cmath>
#include <limits>
#include <string>

#include "generators/all.h"
#include "harness/property.h"
#include "transforms/quaternion.h"
#include "transforms/rotation.h"

namespace transforms::properties {
namespace {

/// | |a b| - 1 | for unit a, b: each input's norm is 1 to ~2 eps, each product
/// component is a four-term sum whose terms total at most 1 in magnitude
/// (Cauchy-Schwarz), adding ~2 eps to the norm, and our own norm adds ~1.5
/// eps more: ~6 eps in all. A wrong sign in any one term moves it by O(1).
constexpr double kProductNormTol = 6 * kEps;

/// q q* against the identity: w = |q|^2 is 1 to 2 (|q| - 1) and the sum's
/// rounding, ~1 eps; the vector part cancels exactly (w x - x w, y z - z y).
constexpr double kInverseTol = 2 * kUnitInputErr + kEps;

/// q* (q v q*) q against v, relative to |v|: two sandwiches, each scaled by
/// |q|^2.
constexpr double kConjugateRoundTripTol = 2 * kSandwichErr;

/// (a b) c against a (b c), component-wise: each side is two products.
constexpr double kAssociativeTol = 4 * kProductErr;

/// normalize(normalize(q)) against normalize(q): the second pass divides a
/// quaternion of norm 1 +- 2.5 eps by its norm (itself ~1.5 eps off),
/// moving each component by up to ~4 eps.
constexpr double kIdempotentTol = 4 * kEps;

// ---- the Hamilton product -------------------------------------------------------------

// Cannot catch a product that is unit but wrong (b a for a b).
// checks: quat.multiply_norm
TRANSFORMS_PROPERTY(QuatMultiply, PreservesUnitNorm, (const Quaternion& a, const Quaternion& b)) {
  const Quaternion ab = quat_multiply(a, b);
  REQUIRE_WITHIN("| |a b| - 1 |", std::fabs(length(ab) - 1.0), kProductNormTol,
                 [&] { return "a b = " + quaternion_token(ab); });
}

// Cannot catch a conjugate and product that are wrong together in a way that still cancels.
TRANSFORMS_PROPERTY(QuatMultiply, TimesConjugateIsIdentity, (const Quaternion& q)) {
  const Quaternion product = quat_multiply(q, quat_conjugate(q));
  REQUIRE_WITHIN("max |q q* - identity|", max_abs_diff(product, Quaternion::identity()),
                 kInverseTol, [&] { return "q q* = " + quaternion_token(product); });
}

// Cannot catch an associative wrong product (b a for a b).
TRANSFORMS_PROPERTY(QuatMultiply, IsAssociative,
                    (const Quaternion& a, const Quaternion& b, const Quaternion& c)) {
  const Quaternion left = quat_multiply(quat_multiply(a, b), c);
  const Quaternion right = quat_multiply(a, quat_multiply(b, c));
  REQUIRE_WITHIN("max |(a b) c - a (b c)|", max_abs_diff(left, right), kAssociativeTol, [&] {
    return "(a b) c = " + quaternion_token(left) + "\na (b c) = " + quaternion_token(right);
  });
}

// Cannot catch errors confined to products of two non-identity quaternions.
TRANSFORMS_PROPERTY(QuatMultiply, IdentityIsNeutral, (const Quaternion& q)) {
  // Exact: every product with a 1 or a 0 is exact, and adding exact zeros
  // changes nothing (including q's subnormal components).
  const Quaternion left = quat_multiply(Quaternion::identity(), q);
  const Quaternion right = quat_multiply(q, Quaternion::identity());
  REQUIRE_WITHIN("max |1 q - q|", max_abs_diff(left, q), kExact,
                 [&] { return "1 q = " + quaternion_token(left); });
  REQUIRE_WITHIN("max |q 1 - q|", max_abs_diff(right, q), kExact,
                 [&] { return "q 1 = " + quaternion_token(right); });
}

// Cannot say which non-commutative product is right.
TRANSFORMS_WITNESS(QuatMultiply, NotCommutative, (const Quaternion& a, const Quaternion& b)) {
  // Claim (false): a b == b a for all rotations. The smallest refutation
  // shrinking finds reads like "90 deg about +x, 90 deg about +y".
  const Quaternion ab = quat_multiply(a, b);
  const Quaternion ba = quat_multiply(b, a);
  const double gap = max_abs_diff(ab, ba);
  if (gap > kGenuineGap) {
    witness("a b = " + quaternion_token(ab) + " but b a = " + quaternion_token(ba) + " (max gap " +
            number_token(gap) + ")");
  }
}

// ---- the conjugate ------------------------------------------------------------------------

// Cannot catch a conjugate off by the sign of all four components (mutant conjugate-flips-w passes:
// -q* rotates like q*).
// checks: quat.conjugate
TRANSFORMS_PROPERTY(QuatConjugate, UndoesRotation, (const Quaternion& q, const Vec3& v)) {
  const Vec3 there = rotate_vector(q, v);
  const Vec3 back = rotate_vector(quat_conjugate(q), there);
  REQUIRE_WITHIN("max |q* (q v q*) q - v| / |v|", max_abs_diff(back, v),
                 kConjugateRoundTripTol * length(v),
                 [&] { return "back = " + vector_token(back); });
}

// ---- normalization ----------------------------------------------------------------------

// Cannot catch a normalize that returns its input unchanged (idempotent too; the next law does).
TRANSFORMS_PROPERTY(Normalize, IsIdempotent, (const AnyQuaternion& input)) {
  const Quaternion once = normalize(input.q);
  const Quaternion twice = normalize(once);
  REQUIRE_WITHIN("max |normalize(normalize(q)) - normalize(q)|", max_abs_diff(twice, once),
                 kIdempotentTol, [&] {
                   return "normalize(q) = " + quaternion_token(once) +
                          "\nnormalize(normalize(q)) = " + quaternion_token(twice);
                 });
}

// Cannot probe the threshold kMinNorm itself (UsableQuaternion starts at 1e-14).
TRANSFORMS_PROPERTY(Normalize, ReturnsUnitAlongInput, (const UsableQuaternion& input)) {
  const Quaternion got = normalize(input.q);
  const Quaternion expected = scaled(input.q, 1.0 / safe_length(input.q));
  REQUIRE_WITHIN("max |normalize(q) - q / |q||", max_abs_diff(got, expected), kNormalizeTol, [&] {
    return "normalize(q) = " + quaternion_token(got) +
           "\nq / |q|      = " + quaternion_token(expected);
  });
}

// Cannot probe the threshold itself (1e-15, where rounding may decide).
// checks: quat.normalize_tiny_identity
TRANSFORMS_PROPERTY(Normalize, TinyBecomesIdentity, (const TinyQuaternion& input)) {
  // Documented (mju_normalize4's rule): below kMinNorm there is no direction
  // to keep, and the answer is exactly the identity.
  const Quaternion got = normalize(input.q);
  require(got == Quaternion::identity(), [&] { return "normalize(q) = " + quaternion_token(got); });
}

// ---- the whole double range (issue 15): "any finite q" ---------------------------------

// quat_norm's doc: accurate for any finite q (no overflow or underflow of the squares).
// Cannot catch an error of a few eps (the tolerance is ours plus the library's).
// checks: quat.norm_full_range
TRANSFORMS_PROPERTY(QuatNorm, AccurateOverTheWholeRange, (const FullRangeQuaternion& input)) {
  const double got = quat_norm(input.q);
  const double expected = safe_length(input.q);
  REQUIRE_WITHIN("|quat_norm(q) - |q||", std::fabs(got - expected),
                 kFullRangeNormTol * expected + kSubnormalSteps, [&] {
                   return "quat_norm(q) = " + number_token(got) +
                          "\n|q|          = " + number_token(expected);
                 });
}

// normalize's doc: exactly the identity below kMinNorm, q / |q| for any other
// finite q. Cannot probe kMinNorm itself (skipped between kTinyNormMax and
// kUsableNormMin, where rounding may decide).
TRANSFORMS_PROPERTY(Normalize, UnitAlongAnyFiniteQuaternion, (const FullRangeQuaternion& input)) {
  const double n = safe_length(input.q);
  const Quaternion got = normalize(input.q);
  if (n <= kTinyNormMax) {
    require(got == Quaternion::identity(),
            [&] { return "normalize(tiny q) = " + quaternion_token(got) + ", not the identity"; });
    return;
  }
  if (n < kUsableNormMin) return;
  const Quaternion expected = unit(input.q);
  REQUIRE_WITHIN("max |normalize(q) - q / |q||", max_abs_diff(got, expected), kNormalizeTol, [&] {
    return "normalize(q) = " + quaternion_token(got) +
           "\nq / |q|      = " + quaternion_token(expected);
  });
}

// Cannot check the message's wording beyond its prefix.
// checks: quat.normalize_checked_errors
TRANSFORMS_PROPERTY(NormalizeChecked, RejectsZeroAndNonFinite, (const BadQuaternion& input)) {
  const Result<Quaternion> got = normalize_checked(input.q);
  const ErrorCode expected = all_finite(input.q) ? ErrorCode::kZeroNorm : ErrorCode::kNonFinite;
  require_rejected(got, expected, "normalize_checked", quaternion_token);
}

// checks: quat.normalize_checked_no_nan
TRANSFORMS_PROPERTY(NormalizeChecked, AcceptsFiniteNonzero, (const UsableQuaternion& input)) {
  const Quaternion got = require_accepted(normalize_checked(input.q));
  const Quaternion expected = scaled(input.q, 1.0 / safe_length(input.q));
  REQUIRE_WITHIN("max |normalize_checked(q) - q / |q||", max_abs_diff(got, expected), kNormalizeTol,
                 [&] { return "normalize_checked(q) = " + quaternion_token(got); });
}

// ---- the canonical sign ------------------------------------------------------------------

// Cannot catch a canonical that picks the wrong one of the two consistently (the next law does).
// checks: quat.canonical_w_nonnegative
TRANSFORMS_PROPERTY(Canonical, SameForAntipodes, (const Quaternion& q)) {
  // Exact: canonical only negates, and negation is exact.
  const Quaternion from_q = canonical(q);
  const Quaternion from_minus_q = canonical(quat_negate(q));
  require(from_q == from_minus_q, [&] {
    return "canonical(q) = " + quaternion_token(from_q) +
           " but canonical(-q) = " + quaternion_token(from_minus_q);
  });
}

// checks: quat.canonical_w_nonnegative
TRANSFORMS_PROPERTY(Canonical, PicksTheNonNegativeForm, (const Quaternion& q)) {
  const Quaternion c = canonical(q);
  require(c == q || c == negated(q),
          [&] { return "canonical(q) = " + quaternion_token(c) + " is neither q nor -q"; });
  require(!is_negative_form(c), [&] {
    return "canonical(q) = " + quaternion_token(c) +
           " has w < 0 (or w == 0 and a negative leading component)";
  });
}

}  // namespace
}  // namespace transforms::properties
