#include "transforms/quaternion.h"

#include <cmath>

#include "format.h"
#include "norm.h"
#include "transforms/tolerances.h"

namespace transforms {

Quaternion quat_multiply(const Quaternion& a, const Quaternion& b) {
  // The Hamilton product written out term by term; i*j = k, j*k = i, k*i = j.
  return Quaternion{
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,  // scalar part
      a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,  // x
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,  // y
      a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,  // z
  };
}

Quaternion quat_conjugate(const Quaternion& q) { return Quaternion{q.w, -q.x, -q.y, -q.z}; }

Quaternion quat_negate(const Quaternion& q) { return Quaternion{-q.w, -q.x, -q.y, -q.z}; }

double quat_dot(const Quaternion& a, const Quaternion& b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

double quat_norm(const Quaternion& q) { return detail::stable_norm(to_wxyz(q)); }

Quaternion normalize(const Quaternion& q) {
  // quat_norm's body, inlined: a call to it (and the scaled norm's rare path
  // kept out of line) ran at 0.77x mju_normalize4 (issue 13).
  const double n = detail::stable_norm(to_wxyz(q));
  // No direction to keep: the identity is the only rotation that is not a
  // guess, and it is what mju_normalize4 returns for the same input.
  if (n < kMinNorm) return Quaternion::identity();
  // Above detail::kPlainNormMax (2^500) 1/n would lose digits (or be 0 for
  // an n above DBL_MAX): the shared rare path divides exactly rescaled
  // components instead (norm.h). Only there, so ordinary input rounds
  // exactly as mju_normalize4's does.
  if (n > detail::kPlainNormMax) [[unlikely]]
    return from_wxyz(detail::divided_by_norm(to_wxyz(q), n));
  const double inv = 1.0 / n;
  return Quaternion{q.w * inv, q.x * inv, q.y * inv, q.z * inv};
}

Result<Quaternion> normalize_checked(const Quaternion& q) {
  if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) {
    return Error{ErrorCode::kNonFinite, "normalize_checked: quaternion " + detail::format_wxyz(q) +
                                            " has a non-finite component"};
  }
  if (quat_norm(q) < kMinNorm) {
    return Error{ErrorCode::kZeroNorm, "normalize_checked: quaternion " + detail::format_wxyz(q) +
                                           " is too small to normalize (norm below 1e-15)"};
  }
  return normalize(q);
}

bool is_unit(const Quaternion& q) {
  const double n = quat_norm(q);
  // A NaN norm fails the comparison, so non-finite input is never unit.
  return std::fabs(n - 1.0) <= kUnitNormTolerance;
}

Quaternion canonical(const Quaternion& q) {
  const double lead = q.w != 0.0 ? q.w : q.x != 0.0 ? q.x : q.y != 0.0 ? q.y : q.z;
  return lead < 0.0 ? quat_negate(q) : q;
}

}  // namespace transforms
