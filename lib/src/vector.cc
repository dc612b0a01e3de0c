#include "transforms/vector.h"

#include <cmath>

#include "format.h"
#include "norm.h"
#include "transforms/tolerances.h"
#include "vector_internal.h"

namespace transforms {

double norm(const Vec3& v) { return detail::stable_norm(v.to_array()); }

Vec3 normalize3(const Vec3& v) {
  // norm's body, inlined, and detail::direction inline (vector_internal.h): as
  // two calls it ran at 0.66x mju_normalize3 (issue 13).
  const double n = detail::stable_norm(v.to_array());
  // Too short to have a direction: fall back to +x, as mju_normalize3 does, so
  // callers that normalize a possibly-zero axis get a valid unit vector.
  if (n < kMinNorm) return Vec3{1.0, 0.0, 0.0};
  return detail::direction(v, n);
}

Result<Vec3> normalize3_checked(const Vec3& v) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
    return Error{ErrorCode::kNonFinite, "normalize3_checked: vector " + detail::format_xyz(v) +
                                            " has a non-finite component"};
  }
  const double n = norm(v);
  if (n < kMinNorm) {
    return Error{ErrorCode::kZeroNorm, "normalize3_checked: vector " + detail::format_xyz(v) +
                                           " is too short to normalize (norm below 1e-15)"};
  }
  return normalize3(v);
}

Mat3 operator*(const Mat3& a, const Mat3& b) {
  Mat3 result;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      result(r, c) = a(r, 0) * b(0, c) + a(r, 1) * b(1, c) + a(r, 2) * b(2, c);
    }
  }
  return result;
}

Mat3 transpose(const Mat3& a) {
  Mat3 result;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) result(r, c) = a(c, r);
  }
  return result;
}

double determinant(const Mat3& a) { return dot(a.row(0), cross(a.row(1), a.row(2))); }

}  // namespace transforms
