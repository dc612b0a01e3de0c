// Laws of the vector unit (vector.h): normalize3 and its checked twin, and
// Mat3's product and transpose (its determinant is QuatToMatrix.HasDeterminantOne's).
#include "harness/property.h"

#include <cmath>
#include <limits>
#include <string>

#include "generators/all.h"
#include "transforms/vector.h"

namespace transforms::properties {
namespace {

/// Mat3 products against ours, entry-wise, for entries of magnitude <= 1 + 1e-6:
/// three-term sums, ~3 eps if summed in another order.
constexpr double kMatrixProductTol = 4 * kEps;

// Cannot catch an error in both.
// checks: mat3.product
TRANSFORMS_PROPERTY(Mat3, ProductMatchesRowsTimesColumns,
                    (const NearRotationMatrix& a, const NearRotationMatrix& b)) {
  // The inputs are nearly orthonormal matrices built in our own arithmetic, so
  // only the toolkit's product is under test.
  const Mat3 got = a.matrix() * b.matrix();
  const Mat3 expected = product(a.matrix(), b.matrix());
  REQUIRE_WITHIN("max |A * B - (A B)|", max_abs_diff(got, expected), kMatrixProductTol);
}

// checks: mat3.transpose
TRANSFORMS_PROPERTY(Mat3, TransposeSwapsRowsAndColumns, (const NearRotationMatrix& m)) {
  // Exact: a transpose only moves entries.
  REQUIRE_WITHIN("max |transpose(M) - M^T|",
                 max_abs_diff(transpose(m.matrix()), transposed(m.matrix())), kExact);
}

// Cannot probe the threshold kMinNorm itself (UsableVec3 starts at 1e-14).
TRANSFORMS_PROPERTY(Normalize3, ReturnsUnitAlongInput, (const UsableVec3& input)) {
  const Vec3 got = normalize3(input.v);
  const Vec3 expected = (1.0 / safe_length(input.v)) * input.v;
  REQUIRE_WITHIN("max |normalize3(v) - v / |v||", max_abs_diff(got, expected), kNormalizeTol, [&] {
    return "normalize3(v) = " + vector_token(got) + "\nv / |v|       = " + vector_token(expected);
  });
}

// ---- the whole double range (issue 15): "any finite v" ---------------------------------

// norm's doc: accurate for any finite v, subnormal to DBL_MAX components (it
// overflowed above ~1.3e154 and underflowed below ~1.5e-154 before issue 15).
// Cannot catch an error of a few eps (the tolerance is ours plus the library's).
// checks: vec.norm_full_range
TRANSFORMS_PROPERTY(Norm, AccurateOverTheWholeRange, (const FullRangeVec3& input)) {
  const double got = norm(input.v);
  const double expected = safe_length(input.v);
  REQUIRE_WITHIN(
      "|norm(v) - |v||", std::fabs(got - expected), kFullRangeNormTol * expected + kSubnormalSteps,
      [&] { return "norm(v) = " + number_token(got) + "\n|v|     = " + number_token(expected); });
}

// normalize3's doc: (1, 0, 0) below kMinNorm, exactly; the direction of any
// other finite v. Cannot probe kMinNorm itself (skipped between kTinyNormMax
// and kUsableNormMin, where rounding may decide).
// checks: vec.normalize3_full_range
TRANSFORMS_PROPERTY(Normalize3, DirectionOfAnyFiniteVector, (const FullRangeVec3& input)) {
  const double n = safe_length(input.v);
  const Vec3 got = normalize3(input.v);
  if (n <= kTinyNormMax) {
    require(got == Vec3{1.0, 0.0, 0.0}, [&] {
      return "normalize3(tiny v) = " + vector_token(got) + ", not exactly (1, 0, 0)";
    });
    return;
  }
  if (n < kUsableNormMin) return;
  const Vec3 expected = unit(input.v);
  REQUIRE_WITHIN("max |normalize3(v) - v / |v||", max_abs_diff(got, expected), kNormalizeTol, [&] {
    return "normalize3(v) = " + vector_token(got) + "\nv / |v|       = " + vector_token(expected);
  });
}

// checks: vec.normalize3_checked_errors
TRANSFORMS_PROPERTY(Normalize3Checked, RejectsZeroAndNonFinite, (const BadVec3& input)) {
  const Result<Vec3> got = normalize3_checked(input.v);
  const ErrorCode expected = all_finite(input.v) ? ErrorCode::kZeroNorm : ErrorCode::kNonFinite;
  require_rejected(got, expected, "normalize3_checked", vector_token);
}

TRANSFORMS_PROPERTY(Normalize3Checked, AcceptsFiniteNonzero, (const UsableVec3& input)) {
  const Vec3 got = require_accepted(normalize3_checked(input.v));
  const Vec3 expected = (1.0 / safe_length(input.v)) * input.v;
  REQUIRE_WITHIN("max |normalize3_checked(v) - v / |v||", max_abs_diff(got, expected),
                 kNormalizeTol, [&] { return "normalize3_checked(v) = " + vector_token(got); });
}

}  // namespace
}  // namespace transforms::properties
