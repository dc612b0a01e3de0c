// Laws of the vector unit (vector.h): normalize3 and its checked twin.
// (Mat3's product, transpose and determinant are exercised by the rotation
// laws, which use the toolkit's determinant and our own matrix products.)
#include "harness/property.h"

#include <string>

#include "generators/text.h"
#include "transforms/vector.h"

namespace transforms::properties {
namespace {

/// normalize3(v) against v / |v| computed by us (overflow-safe): a sum of
/// squares, a sqrt, a division and a scaling each, ~2.5 eps from exact.
constexpr double kNormalizeTol = 6 * kEps;

TRANSFORMS_PROPERTY(Normalize3, ReturnsUnitAlongInput, (const UsableVec3& input)) {
  const Vec3 got = normalize3(input.v);
  const Vec3 expected = (1.0 / safe_norm(components(input.v))) * input.v;
  REQUIRE_WITHIN("max |normalize3(v) - v / |v||", max_abs_diff(got, expected), kNormalizeTol,
                 [&] { return "normalize3(v) = " + vector_token(got) + "\nv / |v|       = " + vector_token(expected); });
}

TRANSFORMS_PROPERTY(Normalize3Checked, RejectsZeroAndNonFinite, (const BadVec3& input)) {
  const Result<Vec3> got = normalize3_checked(input.v);
  require(!got.ok(), [&] { return "accepted, returning " + vector_token(got.value()); });
  const ErrorCode expected = all_finite(input.v) ? ErrorCode::kZeroNorm : ErrorCode::kNonFinite;
  require(got.error().code == expected, [&] {
    return "error code " + std::string(to_string(got.error().code)) + ", expected " +
           std::string(to_string(expected)) + " (message: " + got.error().message + ")";
  });
  require(got.error().message.rfind("normalize3_checked", 0) == 0,
          [&] { return "the message does not name normalize3_checked: " + got.error().message; });
}

TRANSFORMS_PROPERTY(Normalize3Checked, AcceptsFiniteNonzero, (const UsableVec3& input)) {
  const Result<Vec3> got = normalize3_checked(input.v);
  require(got.ok(), [&] { return "rejected: " + got.error().message; });
  const Vec3 expected = (1.0 / safe_norm(components(input.v))) * input.v;
  REQUIRE_WITHIN("max |normalize3_checked(v) - v / |v||", max_abs_diff(got.value(), expected), kNormalizeTol,
                 [&] { return "normalize3_checked(v) = " + vector_token(got.value()); });
}

}  // namespace
}  // namespace transforms::properties
