#include "transforms/nearest_rotation.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "rotation_internal.h"
#include "transforms/detail/symmetric_eigen.h"
#include "transforms/rotation.h"
#include "transforms/tolerances.h"

namespace transforms {
namespace {

struct NearestSolve {
  Quaternion q;
  double relative_gap;
};

bool all_finite(const Mat3& m) {
  for (const double e : m.row_major()) {
    if (!std::isfinite(e)) return false;
  }
  return true;
}

std::string format_matrix(const Mat3& m) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "[[%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g], [%.17g, %.17g, %.17g]]", m(0, 0),
                m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2));
  return buffer;
}

// M / 2^e with its largest entry in [1, 2): the nearest rotation of s M is
// that of M for every s > 0, but K's entries are sums of three of M's (which
// overflow for entries near DBL_MAX) and |M|_F is a sum of squares (which
// underflows for entries below 1e-162, or overflows above 1e154). A power of
// two scales exactly, bar entries below 2^-1022 of the largest (negligible
// beside it). A non-finite M is left as it is: K carries its NaN or inf.
Mat3 scaled_to_unit_range(const Mat3& m) {
  double largest = 0.0;
  for (const double e : m.row_major()) largest = std::fmax(largest, std::fabs(e));
  if (!(largest > 0.0) || !std::isfinite(largest)) return m;
  const int exponent = std::ilogb(largest);
  Mat3 scaled = m;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) scaled(r, c) = std::ldexp(m(r, c), -exponent);
  }
  return scaled;
}

NearestSolve solve(const Mat3& unscaled) {
  const Mat3 m = scaled_to_unit_range(unscaled);
  // tr(R(q)^T M) = q^T K q with, in the order (w, x, y, z), the entries of
  // R(q) from quat_to_matrix expanded (each is quadratic in q):
  const double m00 = m(0, 0), m01 = m(0, 1), m02 = m(0, 2);
  const double m10 = m(1, 0), m11 = m(1, 1), m12 = m(1, 2);
  const double m20 = m(2, 0), m21 = m(2, 1), m22 = m(2, 2);
  const detail::Matrix4 k{{
      {m00 + m11 + m22, m21 - m12, m02 - m20, m10 - m01},
      {m21 - m12, m00 - m11 - m22, m01 + m10, m02 + m20},
      {m02 - m20, m01 + m10, m11 - m00 - m22, m12 + m21},
      {m10 - m01, m02 + m20, m12 + m21, m22 - m00 - m11},
  }};
  // A NaN or inf in M gives every component of v NaN (symmetric_eigen4), and
  // so the NaN the header promises.
  const detail::SymmetricEigen4 eigen = detail::symmetric_eigen4(k);
  const auto& v = eigen.vectors[0];
  // Jacobi's eigenvectors are unit to rounding; normalize keeps the promise
  // that the result is unit to ~1 ulp, and canonical fixes the sign.
  const Quaternion q = canonical(normalize(Quaternion{v[0], v[1], v[2], v[3]}));
  double frobenius = 0.0;
  for (const double e : m.row_major()) frobenius += e * e;
  frobenius = std::sqrt(frobenius);
  // The gap between K's top two eigenvalues is 2 (s2 + s3) (see the header).
  const double gap = 0.5 * (eigen.values[0] - eigen.values[1]);
  return NearestSolve{q, frobenius > 0.0 ? gap / frobenius : 0.0};
}

}  // namespace

Quaternion nearest_rotation_quat(const Mat3& m) { return solve(m).q; }

Mat3 nearest_rotation(const Mat3& m) {
  // The quaternion is unit by construction (or NaN for a non-finite m, the
  // documented answer): the function's own, not a caller's, so not checked
  // again (detail/assert.h).
  return detail::matrix_of(nearest_rotation_quat(m));
}

Result<Quaternion> nearest_rotation_checked(const Mat3& m) {
  if (!all_finite(m)) {
    return Error{ErrorCode::kNonFinite, "nearest_rotation_checked: matrix " + format_matrix(m) +
                                            " has a non-finite entry"};
  }
  const NearestSolve s = solve(m);
  if (!(s.relative_gap >= kNearestRotationMinGap)) {
    return Error{ErrorCode::kNotUnique, "nearest_rotation_checked: matrix " + format_matrix(m) +
                                            " has no unique nearest rotation (relative gap " +
                                            std::to_string(s.relative_gap) + " below 1e-8)"};
  }
  return s.q;
}

Result<Quaternion> matrix_to_quat_checked(const Mat3& r) {
  if (!all_finite(r)) {
    return Error{ErrorCode::kNonFinite,
                 "matrix_to_quat_checked: matrix " + format_matrix(r) + " has a non-finite entry"};
  }
  // R^T R - I, entry by entry: columns must be unit and mutually orthogonal.
  double worst = 0.0;
  for (int a = 0; a < 3; ++a) {
    for (int b = a; b < 3; ++b) {
      const double d = dot(r.column(a), r.column(b)) - (a == b ? 1.0 : 0.0);
      worst = std::fmax(worst, std::fabs(d));
    }
  }
  if (worst > kOrthonormalTolerance) {
    char deviation[64];
    std::snprintf(deviation, sizeof deviation, "%.3g", worst);
    return Error{ErrorCode::kNotOrthonormal,
                 "matrix_to_quat_checked: matrix " + format_matrix(r) +
                     " is not orthonormal (max |R^T R - I| = " + deviation +
                     " > 1e-9); nearest_rotation finds the closest rotation"};
  }
  if (determinant(r) < 0.0) {
    return Error{ErrorCode::kReflection, "matrix_to_quat_checked: matrix " + format_matrix(r) +
                                             " has determinant -1: a reflection, not a rotation"};
  }
  return matrix_to_quat(r);
}

}  // namespace transforms
